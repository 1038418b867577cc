/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * GrassField's properties, one row each, in the order files hold them (the columns: Properties.h). The
 * accessors, the stored values and their defaults, the setters' checks, the serializer, the pseudo-loader's
 * options, the README's table and the tests' every-property and bad-input rows are made from these rows.
 * Every change rebuilds the field (STATE) at its next cull; TRAVERSAL: it may start or stop needing the
 * update traversal.
 */
#ifndef OSGSHADERFX_GRASSFIELDPROPERTIES_H
#define OSGSHADERFX_GRASSFIELDPROPERTIES_H 1

#include <osgShaderFX/Properties.h>

// clang-format off
#define OSGSHADERFX_GRASSFIELD_PROPERTIES(P) \
    P(AreaMin, VEC2_BY_HAND, osg::Vec2, (osg::Vec2(-10.0f, -10.0f)), -1e6f, 1e6f, STATE, "", 0, "m", \
      "one corner of the rectangle in the xy plane, within ±1e6 m") \
    P(AreaMax, VEC2_BY_HAND, osg::Vec2, (osg::Vec2(10.0f, 10.0f)), -1e6f, 1e6f, STATE, "", 0, "m", \
      "the opposite corner, within ±1e6 m") \
    P(GroundHeight, FLOAT_BY_HAND, float, (0.0f), -1e6f, 1e6f, STATE, "", 0, "m", \
      "z of the flat field and its ground quad, within ±1e6 m") \
    P(GroundNode, OBJECT, void, (), "node", "none", STATE, "", 0, "", \
      "a model to grow on: objects sit where rays cast down meet its upward-facing surface") \
    P(Count, UINT_BY_HAND, unsigned int, (2000u), 0u, 16777216u, STATE, "", 0, "objects", \
      "at most 16 777 216") \
    P(Density, FLOAT, float, (0.0f), 0.0f, 1e6f, STATE, "", 0, "objects / m²", \
      "when > 0, sets the count from the area") \
    P(Seed, UINT, unsigned int, (1u), 0u, 4294967295u, STATE, "", 0, "", \
      "the placement's random stream (splitmix64): the same field everywhere") \
    P(WidthRange, VEC2_BY_HAND, osg::Vec2, (osg::Vec2(0.3f, 0.5f)), 0.0f, 100.0f, STATE, "", 0, "m", \
      "each object's width, uniform in the range") \
    P(HeightRange, VEC2_BY_HAND, osg::Vec2, (osg::Vec2(0.4f, 0.7f)), 0.0f, 100.0f, STATE, "", 0, "m", \
      "each object's height, uniform in the range") \
    P(RandomRotation, BOOL, bool, (true), 0, 1, STATE, "", 0, "", \
      "objects turned at random about z") \
    P(GroundMode, ENUM, GrassField::GroundMode, (GrassField::GROUND_AUTO), 0, 2, STATE, "", 0, "", \
      "the textured ground quad: `GROUND_AUTO` (when no ground node), `GROUND_ON`, `GROUND_OFF`") \
    P(GrassImage, IMAGE, osg::Image, (nullptr), "the procedural grass is used instead", "", STATE, "", 0, "", \
      "the blades' RGBA8 texture (alpha: coverage); none: procedural blades") \
    P(ColorShift, FLOAT, float, (0.6f), 0.0f, 1.0f, STATE, "sfx_grassColorShift", 0, "", \
      "how far a bend turns green to straw, 0..1") \
    P(WindDirection, VEC2_BY_HAND, osg::Vec2, (osg::Vec2(1.0f, 0.3f)), 0, 0, STATE, "", 0, "", \
      "in the xy plane, not zero, normalised when used") \
    P(WindStrength, FLOAT, float, (1.0f), 0.0f, 4.0f, STATE | TRAVERSAL, "", 0, "", \
      "scale of every wave's bend, 0..4; 0 is still and costs no per-frame work") \
    P(Waves, OBJECT, void, (), "list", "two", STATE | TRAVERSAL, "", 0, "amplitude (fraction of the height), Hz, m, rad", \
      "up to 8 waves: a slow long one (0.35, 0.375 Hz, 9 m) and a quick short one (0.12, 1.25 Hz, 2.5 m, phase 1)") \
    P(SineMethod, ENUM, GrassField::SineMethod, (GrassField::POLYNOMIAL), 0, 2, STATE, "", 0, "", \
      "`NATIVE_SINE` (GLSL sin), `TAYLOR` (the thesis's), `POLYNOMIAL` (zero at ±π, error 4.0e-4)") \
    P(TaylorOrder, INT_BY_HAND, int, (7), 1, 15, STATE, "", 0, "", \
      "odd, 1..15") \
    P(Transparency, ENUM, GrassField::Transparency, (GrassField::ALPHA_TEST), 0, 2, STATE, "", 0, "", \
      "`ALPHA_TEST`, `ALPHA_TO_COVERAGE`, `SORTED_BLEND` (the thesis's)") \
    P(AlphaCutoff, FLOAT, float, (0.5f), 0.0f, 1.0f, STATE, "sfx_grassAlphaCutoff", 0, "", \
      "alpha below which fragments are discarded, 0..1") \
    P(FadeRange, VEC2_BY_HAND, osg::Vec2, (osg::Vec2(0.0f, 0.0f)), 0, 0, STATE, "", 0, "m", \
      "where objects start to fade and where they are gone; (0, 0): no fade") \
    P(Thinning, BOOL, bool, (false), 0, 1, STATE, "", 0, "", \
      "within the fade range drop whole objects instead") \
    P(TileSize, FLOAT, float, (8.0f), 0.5f, 1000.0f, STATE, "", 0, "m", \
      "side of a tile (one draw each), 0.5..1000") \
    P(Enabled, BOOL, bool, (true), 0, 1, TRAVERSAL, "", 1, "", \
      "`FALSE` draws, picks and builds nothing") \
    P(Obstacles, OBJECT, void, (), "list", "none", STATE | TRAVERSAL, "", 1, "m", \
      "up to 16 spheres or capsules (start, end, radius) the blades bend away from (*Grass that yields*)") \
    P(YieldRecovery, FLOAT, float, (2.0f), 0.0f, 60.0f, STATE, "", 1, "s", \
      "how long a blade takes to stand up again after an obstacle passed, 0..60") \
    P(Paging, ENUM, GrassField::Paging, (GrassField::PAGING_AUTO), 0, 2, STATE, "", 1, "", \
      "`PAGING_AUTO` (paged when the whole field would pass the budget), `PAGING_OFF`, `PAGING_ON` (*Grass over a terrain*)") \
    P(MemoryBudget, FLOAT, float, (256.0f), 1.0f, 65536.0f, STATE, "", 1, "MiB", \
      "what a paged field's pages may hold, 32 bytes per blade and 16 KiB per page, 1..65536") \
    P(PageRange, FLOAT, float, (0.0f), 0.0f, 1e6f, STATE, "", 1, "m", \
      "a paged field's pages are built within this distance of the eye; 0: as far as the budget holds") \
    P(PageSize, FLOAT, float, (32.0f), 4.0f, 4096.0f, STATE, "", 1, "m", \
      "side of a page (one pager request each), 4..4096") \
    P(DensityImage, IMAGE, osg::Image, (nullptr), "the density is the same everywhere", "", STATE, "", 1, "", \
      "density over the area: its first channel, 0..1, scales Density (0: bare)") \
    P(SlopeLimit, FLOAT, float, (60.0f), 0.0f, 90.0f, STATE, "", 1, "°", \
      "on a ground model no blades where the ground is steeper, 0..90") \
    P(LodDistance, FLOAT, float, (0.0f), 0.0f, 1e6f, STATE, "", 1, "m", \
      "from here each doubling of the distance draws half the blades, twice as wide (down to 1/8); 0: all everywhere")
// clang-format on

/// Each enum's values by name, as files and pseudo-loader options write them: E(enum, value).
// clang-format off
#define OSGSHADERFX_GRASSFIELD_ENUMS(E)                                                                                \
    E(GroundMode, GROUND_AUTO) E(GroundMode, GROUND_ON) E(GroundMode, GROUND_OFF)                                      \
    E(SineMethod, NATIVE_SINE) E(SineMethod, TAYLOR) E(SineMethod, POLYNOMIAL)                                         \
    E(Transparency, ALPHA_TEST) E(Transparency, ALPHA_TO_COVERAGE) E(Transparency, SORTED_BLEND)                   \
    E(Paging, PAGING_AUTO) E(Paging, PAGING_OFF) E(Paging, PAGING_ON)
// clang-format on

#endif
