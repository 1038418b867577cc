// Stage: fragment, osgShaderFX::MorphGeometry's own look: the lit colour of the side facing the eye,
// times the texture on unit 0 as TexEnv MODULATE has it.
// Inputs: sfx_frontColor, sfx_backColor (two-sided), sfx_texCoord. Uniforms: sfx_morphTexture (unit 0).
// After Shadow.glsl and Fog.glsl: the shadows received, and the scene's fog last, as fixed function applies it.
// Outputs: gl_FragColor; SFX_MORPH_DEBUG_POSITIONS or _NORMALS (tests only): the vertex stage's value, unclamped.
#pragma import_defines(SFX_MORPH_TWO_SIDED, SFX_MORPH_TEXTURE, SFX_MORPH_DEBUG_POSITIONS, SFX_MORPH_DEBUG_NORMALS)

in vec4 sfx_frontColor;
#ifdef SFX_MORPH_TWO_SIDED
in vec4 sfx_backColor;
#endif
#ifdef SFX_MORPH_TEXTURE
uniform sampler2D sfx_morphTexture;
in vec2 sfx_texCoord;
#endif
#if defined(SFX_MORPH_DEBUG_POSITIONS) || defined(SFX_MORPH_DEBUG_NORMALS)
#define SFX_MORPH_DEBUG
in vec3 sfx_debugValue;
#endif

void main()
{
#ifdef SFX_MORPH_DEBUG
    gl_FragColor = vec4(sfx_debugValue, 1.0);
#else
    vec4 color = sfx_frontColor;
#ifdef SFX_MORPH_TWO_SIDED
    if (!gl_FrontFacing) color = sfx_backColor;
#endif
    // Shadow.glsl: the shadows received; in shadow under ViewDependentShadowMap's shader the scene colour.
    color = sfx_shadowed(color, sfx_shadowSceneColorOf());
#ifdef SFX_MORPH_TEXTURE
    color *= texture(sfx_morphTexture, sfx_texCoord);
#endif
    gl_FragColor = sfx_fog(color);
#endif
}
