// Stage: fragment. Test program: writes the sum of the two interpolated vectors it is given (with
// PassthroughTwo.vert). Inputs: sfx_interpolated, sfx_interpolated2. Outputs: gl_FragColor = their sum.
in vec4 sfx_interpolated;
in vec4 sfx_interpolated2;

void main()
{
    gl_FragColor = sfx_interpolated + sfx_interpolated2;
}
