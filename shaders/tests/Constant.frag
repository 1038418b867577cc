// Stage: fragment. Test program: one flat colour, the floor of shading cost in benchmarks.
// Uniforms: none. Outputs: gl_FragColor = (0.5, 0.5, 0.5, 1).
void main()
{
    gl_FragColor = vec4(0.5, 0.5, 0.5, 1.0);
}
