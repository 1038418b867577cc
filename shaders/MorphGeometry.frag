// Stage: fragment, osgShaderFX::MorphGeometry's own look: the lit colour of the side facing the eye,
// combined with the texture on unit 0 as its osg::TexEnv says (the prelude's sfx_texEnv: SFX_MORPH_TEXENV
// 2 REPLACE, 3 DECAL, 4 BLEND with gl_TextureEnvColor, 5 ADD; MODULATE without it), then the specular
// colour added apart under SFX_MORPH_SEPARATE_SPECULAR (section 3.9, after texturing).
// Inputs: sfx_frontColor, sfx_backColor (two-sided), sfx_frontSpecular, sfx_backSpecular, sfx_texCoord.
// Uniforms: sfx_morphTexture (unit 0).
// After Shadow.glsl and Fog.glsl: the shadows received, and the scene's fog last, as fixed function applies it.
// Outputs: gl_FragColor; SFX_MORPH_DEBUG_POSITIONS or _NORMALS (tests only): the vertex stage's value, unclamped.
#pragma import_defines(SFX_MORPH_TWO_SIDED, SFX_MORPH_SEPARATE_SPECULAR, SFX_MORPH_TEXTURE, SFX_MORPH_TEXENV, SFX_MORPH_DEBUG_POSITIONS, SFX_MORPH_DEBUG_NORMALS)

in vec4 sfx_frontColor;
#ifdef SFX_MORPH_TWO_SIDED
in vec4 sfx_backColor;
#endif
#ifdef SFX_MORPH_SEPARATE_SPECULAR
in vec3 sfx_frontSpecular;
#ifdef SFX_MORPH_TWO_SIDED
in vec3 sfx_backSpecular;
#endif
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
#ifndef SFX_MORPH_TEXENV
#define SFX_MORPH_TEXENV 1
#endif
    color = sfx_texEnv(SFX_MORPH_TEXENV, color, texture(sfx_morphTexture, sfx_texCoord), gl_TextureEnvColor[0].rgb);
#endif
#ifdef SFX_MORPH_SEPARATE_SPECULAR
    vec3 specular = sfx_frontSpecular;
#ifdef SFX_MORPH_TWO_SIDED
    if (!gl_FrontFacing) specular = sfx_backSpecular;
#endif
    color.rgb += specular;
#endif
    gl_FragColor = sfx_fog(color);
#endif
}
