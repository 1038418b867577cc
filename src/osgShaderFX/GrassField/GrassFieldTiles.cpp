/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 * GrassField's drawables from its sorted objects: the template they share, one drawable per run of a tile,
 * a pick tile beside each. The whole field's build and each page's use them alike. */
#include "GrassFieldTiles.h"
#include "GrassFieldPick.h"
#include "GrassFieldRecord.h"

#include <osg/LOD>
#include <osg/Uniform>

#include <limits>

namespace osgShaderFX {
namespace grass {

namespace {

// The tile's bound, not the template's: a ComputeBoundingBoxCallback.
class TileBound : public osg::Drawable::ComputeBoundingBoxCallback
{
public:
    explicit TileBound(const osg::BoundingBox& box) : _box(box) {}
    osg::BoundingBox computeBound(const osg::Drawable&) const override { return _box; }

private:
    osg::BoundingBox _box;
};

osg::Vec3 rootOf(const osg::Vec4ui& o)
{
    return osg::Vec3(bitsFloat(o.x()), bitsFloat(o.y()), bitsFloat(o.z()));
}

} // namespace

osg::ref_ptr<osg::StateSet> objectState(int unit, osg::StateAttribute* buffer, const std::string& name)
{
    osg::ref_ptr<osg::StateSet> ss = new osg::StateSet;
    ss->setName(name);
    ss->setTextureAttribute(unit, buffer);
    ss->addUniform(new osg::Uniform("sfx_grassObjects", unit));
    return ss;
}

osg::ref_ptr<osg::Vec3Array> createTemplate(unsigned int objects)
{
    osg::ref_ptr<osg::Vec3Array> corners = new osg::Vec3Array;
    corners->reserve(8 * std::size_t(objects));
    for (unsigned int k = 0; k < objects; ++k)
        for (float quad : {0.0f, 1.0f})
            for (const osg::Vec2& c : {osg::Vec2(0, 0), osg::Vec2(1, 0), osg::Vec2(1, 1), osg::Vec2(0, 1)})
                corners->push_back(osg::Vec3(c.x() - 0.5f, quad, c.y()));
    return corners;
}

TileDrawables buildTiles(const osg::Vec4uiArray* objects, const std::vector<unsigned int>& start,
                         const std::vector<std::int64_t>& cells, osg::Vec3Array* corners, const osg::Vec4& scale,
                         float reach, float height, const std::string& name, float lodDistance)
{
    TileDrawables built;
    osg::ref_ptr<osg::Geode> geode = new osg::Geode;
    built.draw = geode;
    built.pick = new osg::Geode;
    built.pick->setName("GrassField pick tiles");
    // The levels' widening, one StateSet each, shared by the tiles.
    std::vector<osg::ref_ptr<osg::StateSet>> widen;
    if (lodDistance > 0.0f)
    {
        built.draw = new osg::Group;
        for (unsigned int l = 0; l < kLodLevels; ++l)
        {
            widen.push_back(new osg::StateSet);
            widen.back()->addUniform(new osg::Uniform("sfx_grassWiden", float(1u << l)));
        }
    }
    auto geometry = [&](unsigned int count, unsigned int cell) {
        osg::ref_ptr<osg::Geometry> tile = new osg::Geometry;
        tile->setName(name + std::to_string(cell));
        tile->setUseDisplayList(false);
        tile->setUseVertexBufferObjects(true);
        tile->setVertexArray(corners);
        tile->addPrimitiveSet(new osg::DrawArrays(GL_QUADS, 0, int(8 * count)));
        return tile;
    };
    for (std::size_t t = 0; t + 1 < start.size(); ++t)
        for (unsigned int first = start[t]; first < start[t + 1]; first += kMaxDrawObjects)
        {
            const unsigned int count = std::min(kMaxDrawObjects, start[t + 1] - first);
            osg::BoundingBox box;
            for (unsigned int i = first; i < first + count; ++i) box.expandBy(rootOf((*objects)[i]));
            // Grown by what a blade can reach: its height up, its sway and half width sideways.
            box.expandBy(osg::Vec3(box.xMin() - reach, box.yMin() - reach, box.zMin()));
            box.expandBy(osg::Vec3(box.xMax() + reach, box.yMax() + reach, box.zMax() + height));
            osg::ref_ptr<osg::Geometry> tile = geometry(count, unsigned(cells[t]));
            tile->setComputeBoundingBoxCallback(new TileBound(box));
            tile->getOrCreateStateSet()->addUniform(new osg::Uniform("sfx_grassFirstObject", int(first)));
            built.tiles.push_back(tile);
            built.levels.emplace_back();
            built.pick->addDrawable(new PickTile(objects, first, count, scale));
            if (widen.empty())
            {
                geode->addDrawable(tile.get());
                continue;
            }
            // Far levels: fewer blades of the same run, wider (a level's blades are its first ones), down to one.
            osg::ref_ptr<osg::LOD> lod = new osg::LOD;
            lod->setName(tile->getName());
            float near = 0.0f, far = lodDistance;
            for (unsigned int l = 0; l < kLodLevels; ++l)
            {
                const unsigned int n = std::max(1u, count >> l);
                const bool last = l + 1 == kLodLevels || n == 1u;
                osg::ref_ptr<osg::Geometry> g = tile;
                if (l > 0)
                {
                    g = geometry(n, unsigned(cells[t]));
                    g->setComputeBoundingBoxCallback(new TileBound(box));
                    g->setStateSet(tile->getStateSet());
                    built.levels.back().push_back(g);
                }
                osg::ref_ptr<osg::Geode> level = new osg::Geode;
                level->setStateSet(widen[l].get());
                level->addDrawable(g.get());
                lod->addChild(level.get(), near, last ? std::numeric_limits<float>::max() : far);
                if (last) break;
                near = far;
                far *= 2.0f;
            }
            built.draw->addChild(lod.get());
        }
    return built;
}

} // namespace grass
} // namespace osgShaderFX
