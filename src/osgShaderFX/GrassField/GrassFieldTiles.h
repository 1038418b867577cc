/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Internal: which tile of GrassField's grid each object falls in, at a cost that follows the objects,
 * not the grid. Cells are numbered in 64 bits (row * columns + column); only cells that hold objects
 * become tiles, numbered in cell order. A grid of at most 4 cells per object (plus 4096) is counted in
 * an array, a sparser one in a hash map. Not installed.
 */
#ifndef OSGSHADERFX_GRASSFIELDTILES_H
#define OSGSHADERFX_GRASSFIELDTILES_H 1

#include <osg/Array>
#include <osg/Geode>
#include <osg/Geometry>

#include <algorithm>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace osgShaderFX {
namespace grass {

class TileIndex
{
public:
    /// A grid of `cells` cells over `objects` objects.
    TileIndex(std::int64_t cells, unsigned int objects)
        : _dense(cells <= 4 * std::int64_t(objects) + 4096), _cells(cells)
    {
        if (_dense) _counts.assign(std::size_t(cells), 0);
    }

    /// One more object in `cell`.
    void count(std::int64_t cell)
    {
        if (_dense)
            ++_counts[std::size_t(cell)];
        else
            ++_sparse[cell];
    }

    /// The first object of each tile, in tile order, and the total last; tiles from here on.
    std::vector<unsigned int> finishCounting()
    {
        std::vector<unsigned int> start(1, 0);
        if (_dense)
        {
            // _counts becomes the cell's tile number (for tileOf); empty cells keep no tile.
            for (std::size_t c = 0; c < _counts.size(); ++c)
            {
                if (_counts[c] == 0) continue;
                start.push_back(start.back() + _counts[c]);
                _counts[c] = unsigned(_tileCells.size());
                _tileCells.push_back(std::int64_t(c));
            }
        }
        else
        {
            for (const auto& cell : _sparse) _tileCells.push_back(cell.first);
            std::sort(_tileCells.begin(), _tileCells.end());
            for (std::int64_t cell : _tileCells)
            {
                unsigned int& slot = _sparse[cell];
                start.push_back(start.back() + slot);
                slot = unsigned(start.size() - 2);
            }
        }
        return start;
    }

    /// The tile of a cell that was counted (after finishCounting()).
    unsigned int tileOf(std::int64_t cell) const { return _dense ? _counts[std::size_t(cell)] : _sparse.at(cell); }

    /// The cell of tile t.
    std::int64_t cellOfTile(unsigned int t) const { return _tileCells[t]; }

    /// Whether the grid is counted in an array (else in a hash map).
    bool dense() const { return _dense; }

private:
    bool _dense;
    std::int64_t _cells;
    std::vector<unsigned int> _counts;                      // dense: per cell, the count, then the tile
    std::unordered_map<std::int64_t, unsigned int> _sparse; // sparse: the same, per non-empty cell
    std::vector<std::int64_t> _tileCells;
};

/// Objects per drawable at most: a denser tile is drawn in several, so the shared template (8 vertices per
/// object of the largest) stays under 400 KiB.
const unsigned int kMaxDrawObjects = 4096;

/// The template the drawables share: `objects` objects, two quads crossing at each object's centre, drawn as
/// GL_QUADS without indices or instances (in llvmpipe indices, triangles and instancing all cost more per
/// vertex; the shaders need a compatibility context anyway). Vertex 8 k + j is corner j of object k.
osg::ref_ptr<osg::Vec3Array> createTemplate(unsigned int objects);

/// The objects' texture buffer on `unit`, with the sampler uniform sfx_grassObjects naming it.
osg::ref_ptr<osg::StateSet> objectState(int unit, osg::StateAttribute* buffer, const std::string& name);

/// Distance levels of a tile with LodDistance: level l draws the first 1 / 2^l of its objects (placement order:
/// a uniform subset), each 2^l times as wide.
const unsigned int kLodLevels = 4;

/// What a run of tiles is drawn and picked with.
struct TileDrawables
{
    /// One drawable per run of at most kMaxDrawObjects objects of a tile; with levels, one osg::LOD per run
    /// holding a Geode per level.
    osg::ref_ptr<osg::Group> draw;
    osg::ref_ptr<osg::Geode> pick;                                ///< a PickTile beside each
    std::vector<osg::ref_ptr<osg::Geometry>> tiles;               ///< the runs (level 0)
    std::vector<std::vector<osg::ref_ptr<osg::Geometry>>> levels; ///< each run's levels 1.. (sharing its state)
};

/// The drawables of `objects` (sorted by tile, tile t's from start[t] to start[t + 1], its grid cell
/// cells[t]), drawing `corners` and reading the objects from sfx_grassFirstObject on; each bounded by its
/// blades' roots grown by `reach` sideways and `height` up. Named `name` and the cell. With `lodDistance` > 0,
/// level l from lodDistance * 2^(l - 1) on.
TileDrawables buildTiles(const osg::Vec4uiArray* objects, const std::vector<unsigned int>& start,
                         const std::vector<std::int64_t>& cells, osg::Vec3Array* corners, const osg::Vec4& scale,
                         float reach, float height, const std::string& name, float lodDistance = 0.0f);

} // namespace grass
} // namespace osgShaderFX

#endif
