// Stage: vertex, osgShaderFX::GrassField's ground quad. Inputs: sfx_Vertex, sfx_MultiTexCoord0.
// Uniforms: none beyond the matrices. Outputs: sfx_groundTexCoord (repeating every metre or two).
out vec2 sfx_groundTexCoord;

void main()
{
    sfx_groundTexCoord = sfx_MultiTexCoord0.xy;
    vec4 eye = sfx_ModelViewMatrix * sfx_Vertex;
#ifdef SFX_FOG
    sfx_fogCoord = sfx_fogCoordinateOf(eye.xyz / eye.w);
#endif
    sfx_shadowCoordinates(eye.xyz / eye.w);
    sfx_clip(eye);
    gl_Position = sfx_ModelViewProjectionMatrix * sfx_Vertex;
}
