// Stage: vertex. Test program: transforms the vertex and hands its normal on, nothing else: the least any
// per-vertex lighting does (one attribute more in, one vector out), a second floor in benchmarks.
// Inputs: sfx_Vertex, sfx_Normal. Uniforms: the modelview-projection matrix (built-in or osg_).
// Outputs: gl_Position, sfx_interpolated = (normal, 1).
out vec4 sfx_interpolated;

void main()
{
    sfx_interpolated = vec4(sfx_Normal, 1.0);
    gl_Position = sfx_ModelViewProjectionMatrix * sfx_Vertex;
}
