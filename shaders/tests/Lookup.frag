// Stage: fragment. Test program: one fetch from a table at the first two interpolated components, plus the
// other two (with PassthroughLookup.vert): the per-vertex path's fragment work without its maths.
// Inputs: sfx_interpolated. Uniforms: sfx_table (a 2D texture). Outputs: gl_FragColor = the texel + (z, w, 0, 0).
uniform sampler2D sfx_table;
in vec4 sfx_interpolated;

void main()
{
    gl_FragColor = texture(sfx_table, sfx_interpolated.xy) + vec4(sfx_interpolated.zw, 0.0, 0.0);
}
