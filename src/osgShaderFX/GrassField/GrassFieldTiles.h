/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Internal: which tile of GrassField's grid each object falls in, at a cost that follows the objects,
 * not the grid. Cells are numbered in 64 bits (row * columns + column); only cells that hold objects
 * become tiles, numbered in cell order. A grid of at most 4 cells per object (plus 4096) is counted in
 * an array, a sparser one in a hash map. Not installed.
 */
#ifndef OSGSHADERFX_GRASSFIELDTILES_H
#define OSGSHADERFX_GRASSFIELDTILES_H 1

#include <algorithm>
#include <cstdint>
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

} // namespace grass
} // namespace osgShaderFX

#endif
