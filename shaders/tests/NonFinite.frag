// Stage: fragment. Test program for the NaN scan: writes 0/0 into red and 1/0 into green.
// Uniforms: sfx_zero (set to 0 by the test, so the compiler cannot fold the division).
// Outputs: gl_FragColor = (NaN, +Inf, 0, 1).
uniform float sfx_zero;

void main()
{
    gl_FragColor = vec4(sfx_zero / sfx_zero, 1.0 / sfx_zero, 0.0, 1.0);
}
