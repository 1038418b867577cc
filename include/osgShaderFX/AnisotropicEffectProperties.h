/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * AnisotropicEffect's properties, one row each, in the order files hold them (the columns: Properties.h).
 * The accessors, the stored values and their defaults, the setters' checks, the uniforms, the serializer,
 * the pseudo-loader's options, the README's table and the tests' every-property and bad-input rows are
 * made from these rows.
 */
#ifndef OSGSHADERFX_ANISOTROPICEFFECTPROPERTIES_H
#define OSGSHADERFX_ANISOTROPICEFFECTPROPERTIES_H 1

#include <osgShaderFX/Properties.h>

// clang-format off
#define OSGSHADERFX_ANISOTROPICEFFECT_PROPERTIES(P)                                                                    \
    P(Evaluation, ENUM, AnisotropicEffect::Evaluation, (AnisotropicEffect::ANALYTIC), 0, 2, STATE | TABLE, "", 0, "",  \
      "`ANALYTIC`: the formula per fragment; `LOOKUP_TEXTURE`: per fragment from a table of (L·T, V·T); "             \
      "`PER_VERTEX`: L·N and N·H per vertex into a Blinn-Phong table")                                                 \
    P(TableIndexing, ENUM, AnisotropicEffect::TableIndexing, (AnisotropicEffect::ANGLE), 0, 1, STATE | TABLE, "", 0,   \
      "", "the generated table indexed by the angles (`ANGLE`) or the dot products (`DOT_PRODUCT`, the thesis's)")     \
    P(TableResolution, INT, int, (256), 1, 4096, TABLE, "", 0, "texels a side", "1..4096")                             \
    P(TableFilter, ENUM, AnisotropicEffect::TableFilter, (AnisotropicEffect::LINEAR), 0, 1, TABLE, "", 0, "",          \
      "`LINEAR` or `NEAREST`, texel-centred")                                                                          \
    P(LookupImage, IMAGE, osg::Image, (nullptr), "the table is generated instead", "", TABLE, "", 0, "",               \
      "a user table instead (RGB diffuse, A specular), as `osgFX::AnisotropicLighting` takes")                         \
    P(TangentSource, ENUM, AnisotropicEffect::TangentSource, (AnisotropicEffect::AUTOMATIC), 0, 3, STATE | TANGENTS,   \
      "", 0, "",                                                                                                       \
      "`AUTOMATIC`: the tangent attribute where present, else generated from texture coordinates, else procedural; "  \
      "`TANGENT_ATTRIBUTE`, `TANGENT_MAP`, `PROCEDURAL`")                                                              \
    P(TangentAttributeIndex, INT_BY_HAND, int, (6), 1, 7, STATE | TANGENTS, "", 0, "vertex attribute slot",            \
      "where the tangent attribute is (free in both GL modes: 1, 6, 7)")                                               \
    P(TangentMap, IMAGE, osg::Image, (nullptr), "procedural tangents are used instead", "", STATE, "", 0, "",          \
      "RGB = (xyz + 1) / 2 tangents in object space, at texture coordinate 0")                                         \
    P(ProceduralAxis, VEC3_BY_HAND, osg::Vec3, (osg::Vec3(0.0f, 0.0f, 1.0f)), 0, 0, STATE, "sfx_proceduralAxis", 0,   \
      "object space", "procedural tangents circle the axis (not zero) through `ProceduralCenter`")                     \
    P(ProceduralCenter, VEC3, osg::Vec3, (osg::Vec3(0.0f, 0.0f, 0.0f)), 0, 0, STATE, "sfx_proceduralCenter", 0,        \
      "object space", "a point of the procedural tangents' axis")                                                      \
    P(AmbientColor, VEC4, osg::Vec4, (osg::Vec4(0.05f, 0.05f, 0.05f, 1.0f)), 0, 0, STATE, "sfx_ambient", 0,            \
      "linear RGBA", "k_a")                                                                                            \
    P(DiffuseColor, VEC4, osg::Vec4, (osg::Vec4(0.55f, 0.1f, 0.1f, 1.0f)), 0, 0, STATE, "sfx_diffuse", 0,              \
      "linear RGBA", "k_d, times `DiffuseMap`")                                                                        \
    P(SpecularColor, VEC4, osg::Vec4, (osg::Vec4(0.9f, 0.85f, 0.8f, 1.0f)), 0, 0, STATE, "sfx_specular", 0,            \
      "linear RGBA", "k_s, times `SpecularMap`'s alpha")                                                               \
    P(Exponent, FLOAT, float, (32.0f), 0.0f, 10000.0f, STATE | TABLE, "sfx_exponent", 0, "", "n, 0..10000")            \
    P(DiffuseMap, IMAGE, osg::Image, (nullptr), "the diffuse colour is used alone", "", STATE, "", 0, "",              \
      "multiplies the diffuse colour, at texture coordinate 0")                                                        \
    P(SpecularMap, IMAGE, osg::Image, (nullptr), "the specular colour is used alone", "", STATE, "", 0, "",            \
      "its alpha multiplies the specular colour, at texture coordinate 0")                                             \
    P(FirstTextureUnit, INT, int, (4), 0, 28, STATE, "", 0, "texture unit",                                            \
      "the first unit tried for the effect's textures (table, maps: those it has); units taken above it or by a "     \
      "child's own StateSet are skipped (*Texture units*)")                                                           \
    P(Lights, OBJECT, void, (), "list of `osg::Light`", "light 0", STATE, "", 0, "",                                   \
      "compatibility mode reads `gl_LightSource[n]` for each light's number; aliasing mode the lights given, "        \
      "through uniforms (`addLight`)")                                                                                 \
    P(Enabled, BOOL, bool, (true), 0, 1, NONE, "", 1, "",                                                              \
      "`FALSE` draws the children as they are, as `osgFX::Effect` does")                                               \
    P(UseChildTexture, BOOL, bool, (true), 0, 1, NONE, "", 1, "",                                                      \
      "the children's unit-0 texture combined with the diffuse colour as unit 0's `osg::TexEnv` says (`MODULATE` "     \
      "multiplies it), at the coordinates unit 0's `osg::TexGen` and `osg::TexMat` give")                              \
    P(MaterialSource, ENUM, AnisotropicEffect::MaterialSource, (AnisotropicEffect::EFFECT_MATERIAL), 0, 1, STATE, "",  \
      1, "", "`CHILD_MATERIAL` takes k_a, k_d and k_s from the children's `osg::Material`")                           \
    P(Opacity, FLOAT, float, (1.0f), 0.0f, 1.0f, STATE, "sfx_opacity", 1, "",                                          \
      "multiplies the fragments' alpha, 0..1: under an `osg::BlendFunc` the children fade")                          \
    P(Model, ENUM, AnisotropicEffect::Model, (AnisotropicEffect::STRAND), 0, 3, STATE | TABLE, "", 1, "",              \
      "`STRAND` (the thesis's, above); `HAIR`: Kajiya-Kay with two shifted lobes; `GGX`: anisotropic GGX as "         \
      "glTF's `KHR_materials_anisotropy`; `WARD`: Ward's anisotropic Gaussian (*Lighting models*)")                 \
    P(HairPrimaryShift, FLOAT, float, (0.1f), -4.0f, 4.0f, STATE, "", 1, "along the normal",           \
      "`HAIR`: the primary lobe's tangent T + s N, towards the tip for s > 0; -4..4")                                 \
    P(HairSecondaryShift, FLOAT, float, (-0.15f), -4.0f, 4.0f, STATE, "", 1, "along the normal",       \
      "`HAIR`: the secondary lobe's tangent T + s N; -4..4")                                                          \
    P(HairSecondaryExponent, FLOAT, float, (12.0f), 0.0f, 10000.0f, STATE, "", 1, "",       \
      "`HAIR`: the secondary lobe's exponent (the primary's is `Exponent`), 0..10000")                                \
    P(HairSecondaryTint, VEC4, osg::Vec4, (osg::Vec4(0.75f, 0.55f, 0.35f, 1.0f)), 0, 0, STATE, "", 1,      \
      "linear RGBA", "`HAIR`: the secondary lobe's colour (the primary's is `SpecularColor`)")                        \
    P(HairShiftMap, IMAGE, osg::Image, (nullptr), "no shift or noise is added", "", STATE, "", 1, "",                  \
      "`HAIR`: R - 0.5 added to both shifts, G the noise that masks the secondary lobe; texture coordinate 0")        \
    P(HairNoise, FLOAT, float, (0.5f), 0.0f, 1.0f, STATE, "", 1, "",                                      \
      "`HAIR`: the secondary lobe times mix(1, G, noise) of `HairShiftMap`'s G; 0..1")                                \
    P(Metallic, FLOAT, float, (1.0f), 0.0f, 1.0f, STATE, "", 1, "",                                     \
      "`GGX`: glTF's metallic factor, 0..1 (the base colour is `DiffuseColor`)")                                     \
    P(Roughness, FLOAT, float, (0.4f), 0.0f, 1.0f, STATE, "", 1, "",                                    \
      "`GGX`: glTF's perceptual roughness, 0..1; alpha = roughness^2, at least 10^-3")                               \
    P(AnisotropyStrength, FLOAT, float, (0.6f), -1.0f, 1.0f, STATE, "", 1, "",                          \
      "`GGX`: glTF's anisotropyStrength, -1..1: 0 is isotropic; below 0 stretches across the direction (glTF: 0..1)") \
    P(AnisotropyRotation, FLOAT, float, (0.0f), -100.0f, 100.0f, STATE, "", 1, "radians",               \
      "`GGX`: glTF's anisotropyRotation, counter-clockwise from the tangent about the normal")                        \
    P(AnisotropyTexture, IMAGE, osg::Image, (nullptr), "the direction is the tangent's", "", STATE, "", 1, "",         \
      "`GGX`: glTF's anisotropyTexture: RG the direction ((x + 1) / 2 in tangent, bitangent), B times the strength")  \
    P(DielectricF0, FLOAT, float, (0.04f), 0.0f, 1.0f, STATE, "", 1, "",                                      \
      "`GGX`: the reflectance at normal incidence of the non-metal part (glTF: 0.04, IOR 1.5)")                      \
    P(WardRoughnessX, FLOAT, float, (0.1f), 0.0001f, 1.0f, STATE, "", 1, "",                          \
      "`WARD`: alpha_x, the highlight's spread along the tangent, 0.0001..1")                                         \
    P(WardRoughnessY, FLOAT, float, (0.35f), 0.0001f, 1.0f, STATE, "", 1, "",                         \
      "`WARD`: alpha_y, its spread across the tangent, 0.0001..1")
// clang-format on

/// Each enum's values by name, as files and pseudo-loader options write them: E(enum, value).
// clang-format off
#define OSGSHADERFX_ANISOTROPICEFFECT_ENUMS(E)                                                                         \
    E(Evaluation, ANALYTIC) E(Evaluation, LOOKUP_TEXTURE) E(Evaluation, PER_VERTEX)                                    \
    E(TableIndexing, DOT_PRODUCT) E(TableIndexing, ANGLE)                                                              \
    E(TableFilter, LINEAR) E(TableFilter, NEAREST)                                                                     \
    E(TangentSource, AUTOMATIC) E(TangentSource, TANGENT_ATTRIBUTE) E(TangentSource, TANGENT_MAP)                      \
    E(TangentSource, PROCEDURAL)                                                                                       \
    E(MaterialSource, EFFECT_MATERIAL) E(MaterialSource, CHILD_MATERIAL)                                               \
    E(Model, STRAND) E(Model, HAIR) E(Model, GGX) E(Model, WARD)
// clang-format on

#endif
