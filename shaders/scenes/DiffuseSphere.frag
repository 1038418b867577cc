// Stage: fragment. Lambert diffuse with one directional light, evaluated per fragment.
// Inputs: sfx_eyeNormal, sfx_eyeLight. Uniforms: sfx_ambient, sfx_diffuse (RGBA).
// Outputs: gl_FragColor = ambient + diffuse * max(N.L, 0), alpha 1.
uniform vec4 sfx_ambient;
uniform vec4 sfx_diffuse;

in vec3 sfx_eyeNormal;
in vec3 sfx_eyeLight;

void main()
{
    float lambert = max(sfx_clampedDot(sfx_safeNormalize(sfx_eyeNormal), sfx_safeNormalize(sfx_eyeLight)), 0.0);
    gl_FragColor = vec4(sfx_ambient.rgb + sfx_diffuse.rgb * lambert, 1.0);
}
