// Stage: fragment, osgShaderFX::GrassField's ground quad (after GrassFieldGround.vert).
// Inputs: sfx_groundTexCoord. Uniforms: sfx_groundTexture. Outputs: gl_FragColor, opaque.
uniform sampler2D sfx_groundTexture;
in vec2 sfx_groundTexCoord;

void main()
{
    gl_FragColor = vec4(texture(sfx_groundTexture, sfx_groundTexCoord).rgb, 1.0);
}
