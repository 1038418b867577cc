// Stage: fragment, osgShaderFX::GrassField's ground quad (after GrassFieldGround.vert).
// Inputs: sfx_groundTexCoord. Uniforms: sfx_groundTexture. Outputs: gl_FragColor, opaque, shadowed and
// fogged (after Shadow.glsl and Fog.glsl).
uniform sampler2D sfx_groundTexture;
in vec2 sfx_groundTexCoord;

void main()
{
    vec4 color = vec4(texture(sfx_groundTexture, sfx_groundTexCoord).rgb, 1.0);
    gl_FragColor = sfx_fog(sfx_shadowed(color, color * sfx_shadowSceneColorOf())); // Shadow.glsl, Fog.glsl
}
