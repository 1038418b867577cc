// Stage: vertex. Test program: transforms the vertex, nothing else.
// Inputs: sfx_Vertex. Uniforms: the modelview-projection matrix (built-in or osg_).
// Outputs: gl_Position.
void main()
{
    gl_Position = sfx_ModelViewProjectionMatrix * sfx_Vertex;
}
