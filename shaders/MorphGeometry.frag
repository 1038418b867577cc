// Stage: fragment, osgShaderFX::MorphGeometry: Lambert shading under a headlight.
// Inputs: sfx_eyeNormal, sfx_color. Uniforms: sfx_morphColor.
// Outputs: gl_FragColor; SFX_MORPH_DEBUG_POSITIONS or _NORMALS (tests only): the vertex stage's value, unclamped.
#pragma import_defines(SFX_MORPH_DEBUG_POSITIONS, SFX_MORPH_DEBUG_NORMALS)
uniform vec4 sfx_morphColor;

in vec3 sfx_eyeNormal;
in vec4 sfx_color;
#if defined(SFX_MORPH_DEBUG_POSITIONS) || defined(SFX_MORPH_DEBUG_NORMALS)
#define SFX_MORPH_DEBUG
in vec3 sfx_debugValue;
#endif

void main()
{
#ifdef SFX_MORPH_DEBUG
    gl_FragColor = vec4(sfx_debugValue, 1.0);
#else
    vec3 n = sfx_safeNormalize(sfx_eyeNormal);
    // Two-sided: a morph may turn faces away.
    float lambert = abs(n.z);
    vec4 base = sfx_morphColor * sfx_color;
    gl_FragColor = vec4(base.rgb * (0.2 + 0.8 * lambert), base.a);
#endif
}
