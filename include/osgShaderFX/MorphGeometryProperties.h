/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * MorphGeometry's properties, one row each, in the order files hold them (the columns: Properties.h). The
 * accessors, the stored values and their defaults, the setters' checks, the serializer, the pseudo-loader's
 * options (and what the .morph loader passes on to each morph it makes), the README's table and the tests'
 * every-property and bad-input rows are made from these rows. STATE: the morph's state is rebuilt; BOUND:
 * its bound; TRAVERSAL: it may start or stop needing the update traversal.
 */
#ifndef OSGSHADERFX_MORPHGEOMETRYPROPERTIES_H
#define OSGSHADERFX_MORPHGEOMETRYPROPERTIES_H 1

#include <osgShaderFX/Properties.h>

// clang-format off
#define OSGSHADERFX_MORPHGEOMETRY_PROPERTIES(P) \
    P(AllowWeightsOutsideUnitRange, BOOL_BY_HAND, bool, (false), 0, 1, STATE | BOUND, "", 0, "", \
      "`TRUE` lets weights extrapolate") \
    P(WeightMode, ENUM, MorphGeometry::WeightMode, (MorphGeometry::STATIC), 0, 3, STATE | BOUND | TRAVERSAL, "", 0, "", \
      "`STATIC`: the weights as set, no per-frame work; `TIME_DRIVEN`: every weight times curve(t); `SEQUENCE`: curve(t) walks base → target 0 → target 1 …; `ANIMATED`: the weights as osgAnimation's channels set them each frame (`osgShaderFX::UpdateMorph`)") \
    P(Curve, ENUM, MorphGeometry::Curve, (MorphGeometry::SMOOTH_THERE_AND_BACK), 0, 3, NONE, "", 0, "", \
      "`SMOOTH_THERE_AND_BACK` (the thesis's), `LINEAR_THERE_AND_BACK`, `SMOOTH_ONE_WAY`, `LINEAR_ONE_WAY`") \
    P(Period, OBJECT, void, (), "double", "4", NONE, "", 0, "s", \
      "one cycle of the curve, at least 1e-6 (a float in first-release `.osgb` files: written by the class)") \
    P(MorphNormals, BOOL, bool, (true), 0, 1, STATE, "", 0, "", \
      "blend normals where targets have them") \
    P(Targets, OBJECT, void, (), "list", "none", STATE | BOUND, "", 0, "", \
      "up to 32 targets: name, type (`ABSOLUTE` positions or `RELATIVE` displacements, stored as displacements), weight, positions and optional normals (`addTarget`)") \
    P(Enabled, BOOL, bool, (true), 0, 1, NONE, "", 1, "", \
      "`FALSE` draws the base shape with the user's shading") \
    P(Lights, OBJECT, void, (), "list of `osg::Light`", "none: osgViewer's headlight values", STATE | TRAVERSAL, "", 1, "", \
      "the lights its own look reads in aliasing mode, 1..8 (compatibility mode reads every light OSG applies)") \
    P(TargetPrecision, ENUM, MorphGeometry::TargetPrecision, (MorphGeometry::FULL_FLOAT), 0, 1, STATE, "", 1, "", \
      "how the GPU stores the targets: `FULL_FLOAT` (16 bytes a vertex, 12 packed, exact) or `HALF_FLOAT` (8 bytes, 6 packed; each component within 2^-11 of itself, packed ones down to 2^-29 of their target's largest; a morph with a displacement beyond 65504 stays full, with a message)")
// clang-format on

/// Each enum's values by name, as files and pseudo-loader options write them: E(enum, value).
// clang-format off
#define OSGSHADERFX_MORPHGEOMETRY_ENUMS(E) \
    E(WeightMode, STATIC) E(WeightMode, TIME_DRIVEN) E(WeightMode, SEQUENCE) E(WeightMode, ANIMATED) \
    E(Curve, SMOOTH_THERE_AND_BACK) E(Curve, LINEAR_THERE_AND_BACK) E(Curve, SMOOTH_ONE_WAY) E(Curve, LINEAR_ONE_WAY) \
    E(TargetPrecision, FULL_FLOAT) E(TargetPrecision, HALF_FLOAT)
// clang-format on

#endif
