// Stage: fragment, osgShaderFX::GrassField's ground quad (after GrassFieldGround.vert).
// Inputs: sfx_groundTexCoord. Uniforms: sfx_groundTexture. Outputs: gl_FragColor, opaque, fogged (after
// Fog.glsl).
uniform sampler2D sfx_groundTexture;
in vec2 sfx_groundTexCoord;

void main()
{
    gl_FragColor = sfx_fog(vec4(texture(sfx_groundTexture, sfx_groundTexCoord).rgb, 1.0)); // Fog.glsl
}
