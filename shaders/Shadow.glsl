// Stage: fragment, the effect kit's shadow module (src/osgShaderFX/kit/Shadow.h): shadows received from
// an osgShadow technique above, applied to an effect's colour as the technique's receiving state applies
// them to a plain model.
// Inputs: sfx_shadowCoord0 (and sfx_shadowCoord1), the vertex stage's sfx_shadowCoordinates(). Uniforms:
// the technique's own, set on its StateSet (ViewDependentShadowMap: shadowTexture0, shadowTexture1;
// ShadowMap: osgShadow_shadowTexture, osgShadow_ambientBias); SFX_SHADOW_UNIFORMS (contexts with
// aliasing) sfx_shadowSceneColor for gl_FrontLightModelProduct.sceneColor. Defines: SFX_SHADOW (1
// ViewDependentShadowMap without shaders, 2 with its shader, 3 ShadowMap), absent where nothing is
// received: then sfx_shadowed() returns the lit colour.
#pragma import_defines(SFX_SHADOW, SFX_SHADOW_UNIT1, SFX_SHADOW_UNIFORMS)

#ifdef SFX_SHADOW
in vec4 sfx_shadowCoord0;
#ifdef SFX_SHADOW_UNIT1
in vec4 sfx_shadowCoord1;
#endif
#if SFX_SHADOW == 3
uniform sampler2DShadow osgShadow_shadowTexture;
uniform vec2 osgShadow_ambientBias;
#else
uniform sampler2DShadow shadowTexture0;
#ifdef SFX_SHADOW_UNIT1
uniform sampler2DShadow shadowTexture1;
#endif
#endif
#ifdef SFX_SHADOW_UNIFORMS
uniform vec4 sfx_shadowSceneColor;
#endif
#endif

// The lit fraction at this fragment: the maps' depth comparisons (1 lit, 0 in shadow), their product
// with two maps.
float sfx_shadowLit()
{
#if !defined(SFX_SHADOW)
    return 1.0;
#elif SFX_SHADOW == 3
    return textureProj(osgShadow_shadowTexture, sfx_shadowCoord0);
#elif defined(SFX_SHADOW_UNIT1)
    return textureProj(shadowTexture0, sfx_shadowCoord0) * textureProj(shadowTexture1, sfx_shadowCoord1);
#else
    return textureProj(shadowTexture0, sfx_shadowCoord0);
#endif
}

// The scene's colour, emission plus the material's ambient times the light model's (OpenGL 2.1, section
// 2.14.1), what a fragment in shadow keeps under ViewDependentShadowMap's shader.
vec4 sfx_shadowSceneColorOf()
{
#if defined(SFX_SHADOW_UNIFORMS)
    return sfx_shadowSceneColor;
#else
    return gl_FrontLightModelProduct.sceneColor;
#endif
}

// `lit` as the technique shadows it, `unlit` what the effect draws with no light's share (emission and
// ambient): 1 fixed function's MODULATE by the comparison, lit s; 2 ViewDependentShadowMap's shader,
// mix(unlit, lit, s); 3 ShadowMap's, lit (b.x + s b.y). Both clamped to [0, 1] first, as the plain model's
// colour is before the technique's fragment stage sees it. Alpha as lit's.
vec4 sfx_shadowed(vec4 lit, vec4 unlit)
{
#if !defined(SFX_SHADOW)
    return lit;
#else
    float s = sfx_shadowLit();
    lit = clamp(lit, 0.0, 1.0);
    unlit = clamp(unlit, 0.0, 1.0);
#if SFX_SHADOW == 1
    return vec4(lit.rgb * s, lit.a);
#elif SFX_SHADOW == 2
    return vec4(mix(unlit.rgb, lit.rgb, s), lit.a);
#else
    return vec4(lit.rgb * (osgShadow_ambientBias.x + s * osgShadow_ambientBias.y), lit.a);
#endif
#endif
}
