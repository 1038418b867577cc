// Stage: fragment. Test program: writes the interpolated vector it is given (with PassthroughNormal.vert).
// Inputs: sfx_interpolated. Outputs: gl_FragColor = sfx_interpolated.
in vec4 sfx_interpolated;

void main()
{
    gl_FragColor = sfx_interpolated;
}
