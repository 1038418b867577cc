// Stage: vertex. Test program: hands on two components of the normal, mapped to [0, 1], and the texture
// coordinate in one vector, nothing else: the inputs and the output of AnisotropicEffect's per-vertex
// stages for one light without their maths, a floor in benchmarks (with Lookup.frag).
// Inputs: sfx_Vertex, sfx_Normal, sfx_MultiTexCoord0. Uniforms: the modelview-projection matrix (built-in or
// osg_). Outputs: gl_Position, sfx_interpolated = (normal.xy * 0.5 + 0.5, s, t).
out vec4 sfx_interpolated;

void main()
{
    sfx_interpolated = vec4(sfx_Normal.xy * 0.5 + 0.5, sfx_MultiTexCoord0.xy);
    gl_Position = sfx_ModelViewProjectionMatrix * sfx_Vertex;
}
