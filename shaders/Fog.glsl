// Stage: fragment, the effect kit's fog module (src/osgShaderFX/kit/Fog.h): the scene's fog applied to an
// effect's colour as fixed function applies it (OpenGL 2.1, section 3.10), after everything else.
// Inputs: sfx_fogCoord (the vertex stage's sfx_fogCoordinateOf(), interpolated). Uniforms: compatibility
// mode reads gl_Fog; SFX_FOG_UNIFORMS (contexts with aliasing) reads sfx_fogColor and sfx_fogParams
// (start, end, density). Defines: SFX_FOG (1 LINEAR, 2 EXP, 3 EXP2), absent without GL_FOG: then
// sfx_fog() returns its colour.
#pragma import_defines(SFX_FOG, SFX_FOG_UNIFORMS, SFX_FOG_COORDINATE, SFX_FOG_RADIAL)

#ifdef SFX_FOG
in float sfx_fogCoord;
#ifdef SFX_FOG_UNIFORMS
uniform vec4 sfx_fogColor;
uniform vec3 sfx_fogParams;
#endif
#endif

// The colour, clamped to [0, 1] as fixed function's is before fog, with the fog blended in by
// f = (end - c) / (end - start), exp(-density c) or exp(-(density c)^2), f clamped to [0, 1]:
// C' = f C + (1 - f) C_fog; alpha as it was. c is |z| per fragment (the vertex stage passes z), or the
// radial distance or fog coordinate as the vertex stage gave it.
vec4 sfx_fog(vec4 color)
{
#ifdef SFX_FOG
#ifdef SFX_FOG_UNIFORMS
    vec3 fogColor = sfx_fogColor.rgb;
    float start = sfx_fogParams.x, end = sfx_fogParams.y, density = sfx_fogParams.z;
#else
    vec3 fogColor = gl_Fog.color.rgb;
    float start = gl_Fog.start, end = gl_Fog.end, density = gl_Fog.density;
#endif
#if defined(SFX_FOG_COORDINATE) || defined(SFX_FOG_RADIAL)
    float c = sfx_fogCoord;
#else
    float c = abs(sfx_fogCoord);
#endif
    color = clamp(color, 0.0, 1.0);
#if SFX_FOG == 1
    // end == start: a step at the start, never a division by zero.
    float f = end != start ? (end - c) / (end - start) : (c < start ? 1.0 : 0.0);
#elif SFX_FOG == 3
    float f = exp(-(density * c) * (density * c));
#else
    float f = exp(-density * c);
#endif
    color.rgb = mix(fogColor, color.rgb, clamp(f, 0.0, 1.0));
#endif
    return color;
}
