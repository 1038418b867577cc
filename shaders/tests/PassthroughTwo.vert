// Stage: vertex. Test program: hands on the position and the normal with the texture coordinate in their
// fourth components, nothing else: the inputs and the two output vectors of AnisotropicEffect's per-pixel
// stages without their maths, a floor in benchmarks.
// Inputs: sfx_Vertex, sfx_Normal, sfx_MultiTexCoord0. Uniforms: the modelview-projection matrix (built-in or
// osg_). Outputs: gl_Position, sfx_interpolated = (position, s), sfx_interpolated2 = (normal, t).
out vec4 sfx_interpolated;
out vec4 sfx_interpolated2;

void main()
{
    sfx_interpolated = vec4(sfx_Vertex.xyz, sfx_MultiTexCoord0.x);
    sfx_interpolated2 = vec4(sfx_Normal, sfx_MultiTexCoord0.y);
    gl_Position = sfx_ModelViewProjectionMatrix * sfx_Vertex;
}
