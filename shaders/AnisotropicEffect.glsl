// osgShaderFX::AnisotropicEffect, shared by both stages (prepended to .vert and .frag).
// Defines (set by the effect): SFX_ALIASING, SFX_ANISO_LOOKUP, SFX_ANISO_PER_VERTEX (else analytic),
// SFX_ANISO_ANGLE, SFX_ANISO_TANGENT_MAP, SFX_ANISO_TANGENT_PROCEDURAL (else the attribute with a
// procedural fallback), SFX_ANISO_DIFFUSE_MAP, SFX_ANISO_SPECULAR_MAP, SFX_ANISO_CHILD_TEXTURE (the
// children's unit 0 combined with the diffuse colour), SFX_ANISO_CHILD_MATERIAL (k_a, k_d, k_s from
// gl_FrontMaterial), SFX_ANISO_LIGHT_COUNT (1..8), SFX_ANISO_LIGHT_NUMBERS (the OSG light numbers,
// "0" or "0, 3": constant indices into gl_LightSource); SFX_TEXGEN and SFX_TEXENV (unit 0's TexGen and
// TexEnv for the child texture: src/osgShaderFX/kit/DrawState.h); the model other than the strands'
// (SFX_ANISO_HAIR, SFX_ANISO_GGX, SFX_ANISO_WARD: AnisotropicEffectModels.glsl) and its map
// (SFX_ANISO_MODEL_MAP: HAIR's shift map, GGX's direction texture).
// Uniforms: the lights (gl_LightSource by number, or the effect's own in aliasing mode).
#pragma import_defines(SFX_ALIASING, SFX_ANISO_LOOKUP, SFX_ANISO_PER_VERTEX, SFX_ANISO_ANGLE, SFX_ANISO_TANGENT_MAP, SFX_ANISO_TANGENT_PROCEDURAL, SFX_ANISO_DIFFUSE_MAP, SFX_ANISO_SPECULAR_MAP, SFX_ANISO_CHILD_TEXTURE, SFX_ANISO_CHILD_MATERIAL, SFX_ANISO_LIGHT_COUNT, SFX_ANISO_LIGHT_NUMBERS, SFX_TEXENV, SFX_ANISO_HAIR, SFX_ANISO_GGX, SFX_ANISO_WARD, SFX_ANISO_MODEL_MAP)

#ifndef SFX_ANISO_LIGHT_COUNT
#define SFX_ANISO_LIGHT_COUNT 1
#endif
#ifndef SFX_ANISO_LIGHT_NUMBERS
#define SFX_ANISO_LIGHT_NUMBERS 0
#endif
#if defined(SFX_ANISO_HAIR) || defined(SFX_ANISO_GGX) || defined(SFX_ANISO_WARD)
#define SFX_ANISO_SURFACE_MODEL // lit with the normal as well as the tangent
#endif
#if defined(SFX_ANISO_TANGENT_MAP) || defined(SFX_ANISO_SURFACE_MODEL)
#define SFX_ANISO_NORMAL // the fragment stage reads the interpolated normal
#endif
#if defined(SFX_ANISO_DIFFUSE_MAP) || defined(SFX_ANISO_SPECULAR_MAP) || defined(SFX_ANISO_TANGENT_MAP) || defined(SFX_ANISO_CHILD_TEXTURE) || defined(SFX_ANISO_MODEL_MAP)
#define SFX_ANISO_TEXCOORD
#endif
// The children's texture reads unit 0's coordinate as fixed function makes it (generated under unit 0's
// osg::TexGen, through its osg::TexMat); the effect's maps read the model's own. With both, the child's
// goes apart.
#if defined(SFX_ANISO_CHILD_TEXTURE) && (defined(SFX_ANISO_DIFFUSE_MAP) || defined(SFX_ANISO_SPECULAR_MAP) || defined(SFX_ANISO_TANGENT_MAP) || defined(SFX_ANISO_MODEL_MAP))
#define SFX_ANISO_CHILD_TEXCOORD
#endif
// Per vertex, the lights' lookup coordinates (and the texture coordinate after them) two to a vec4:
// on llvmpipe each output vector costs more than its components.
#ifdef SFX_ANISO_PER_VERTEX
#ifdef SFX_ANISO_TEXCOORD
#define SFX_ANISO_PACKED ((SFX_ANISO_LIGHT_COUNT + 2) / 2)
#else
#define SFX_ANISO_PACKED ((SFX_ANISO_LIGHT_COUNT + 1) / 2)
#endif
#endif

#ifdef SFX_ALIASING
uniform mat4 osg_ViewMatrix;
uniform vec4 sfx_lightPosition[SFX_ANISO_LIGHT_COUNT]; // w = 0: direction towards the light
uniform vec4 sfx_lightDiffuse[SFX_ANISO_LIGHT_COUNT];
uniform vec4 sfx_lightSpecular[SFX_ANISO_LIGHT_COUNT];
uniform float sfx_lightEyeSpace[SFX_ANISO_LIGHT_COUNT]; // 1: position given in eye space
#else
// Constant, so the unrolled light loop reads gl_LightSource at fixed indices.
const int sfx_lightNumber[SFX_ANISO_LIGHT_COUNT] = int[SFX_ANISO_LIGHT_COUNT](SFX_ANISO_LIGHT_NUMBERS);
#endif

// Eye-space position (w = 0: direction) and colours of light i.
vec4 sfx_anisoLightPosition(int i)
{
#ifdef SFX_ALIASING
    return sfx_lightEyeSpace[i] > 0.5 ? sfx_lightPosition[i] : osg_ViewMatrix * sfx_lightPosition[i];
#else
    return gl_LightSource[sfx_lightNumber[i]].position;
#endif
}

vec3 sfx_anisoLightDiffuse(int i)
{
#ifdef SFX_ALIASING
    return sfx_lightDiffuse[i].rgb;
#else
    return gl_LightSource[sfx_lightNumber[i]].diffuse.rgb;
#endif
}

vec3 sfx_anisoLightSpecular(int i)
{
#ifdef SFX_ALIASING
    return sfx_lightSpecular[i].rgb;
#else
    return gl_LightSource[sfx_lightNumber[i]].specular.rgb;
#endif
}

// Unit vector from the surface point towards light i.
vec3 sfx_anisoLightVector(int i, vec3 eyePosition)
{
    vec4 p = sfx_anisoLightPosition(i);
    return sfx_safeNormalize(p.w == 0.0 ? p.xyz : p.xyz / p.w - eyePosition);
}
