// Stage: fragment, osgShaderFX::GrassField: the alpha-textured blade, yellower as it bends.
// Inputs: sfx_blade (texture coordinate xy; z the bend's sine at this height, 0 at the root; w brightness),
// sfx_fade (fading without thinning). Uniforms: sfx_grassTexture, sfx_grassColorShift, sfx_grassAlphaCutoff.
// Outputs: gl_FragColor (alpha tested or blended, shadowed and fogged: after Shadow.glsl and Fog.glsl); SFX_GRASS_DEBUG_PROBE (tests
// only): the probe's value.
#pragma import_defines(SFX_GRASS_COLOR_SHIFT, SFX_GRASS_ALPHA_TEST, SFX_GRASS_FADE, SFX_GRASS_THINNING, SFX_GRASS_DEBUG_PROBE)
uniform sampler2D sfx_grassTexture;
uniform float sfx_grassColorShift;
uniform float sfx_grassAlphaCutoff;

in vec4 sfx_blade;
#if defined(SFX_GRASS_FADE) && !defined(SFX_GRASS_THINNING)
flat in float sfx_fade;
#endif
#ifdef SFX_GRASS_DEBUG_PROBE
in vec4 sfx_debugProbe;
#endif

void main()
{
#ifdef SFX_GRASS_DEBUG_PROBE
    gl_FragColor = sfx_debugProbe;
#else
    vec4 color = texture(sfx_grassTexture, sfx_blade.xy);
#if defined(SFX_GRASS_FADE) && !defined(SFX_GRASS_THINNING)
    color.a *= sfx_fade;
#endif
#ifdef SFX_GRASS_ALPHA_TEST
    if (color.a < sfx_grassAlphaCutoff) discard;
#endif
    color.rgb *= sfx_blade.w;
#ifdef SFX_GRASS_COLOR_SHIFT
    // The thesis took the mean offset off the green; here the bend turns green to straw.
    float shift = sfx_grassColorShift * sfx_blade.z;
    color.rgb = mix(color.rgb, vec3(color.g * 0.95, color.g * 0.85, color.b * 0.4), shift);
#endif
    // Shadow.glsl: the shadows received (in shadow under ViewDependentShadowMap's shader, the blade times
    // the scene colour, as OSG's shader has a textured model), then Fog.glsl: the scene's fog last.
    gl_FragColor = sfx_fog(sfx_shadowed(color, color * sfx_shadowSceneColorOf()));
#endif
}
