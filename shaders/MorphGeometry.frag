// Stage: fragment, osgShaderFX::MorphGeometry's own look: the lit colour of the side facing the eye,
// combined with the texture on unit 0 as its osg::TexEnv says (OpenGL 2.1, table 3.22: SFX_MORPH_TEXENV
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
    vec4 texel = texture(sfx_morphTexture, sfx_texCoord);
#if SFX_MORPH_TEXENV == 2
    color = texel;
#elif SFX_MORPH_TEXENV == 3
    color.rgb = mix(color.rgb, texel.rgb, texel.a);
#elif SFX_MORPH_TEXENV == 4
    color = vec4(mix(color.rgb, gl_TextureEnvColor[0].rgb, texel.rgb), color.a * texel.a);
#elif SFX_MORPH_TEXENV == 5
    color = clamp(vec4(color.rgb + texel.rgb, color.a * texel.a), 0.0, 1.0);
#else
    color *= texel;
#endif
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
