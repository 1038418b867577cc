/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Internal: refusing and surviving cycles in the scene graph. OSG does not guard against a node that
 * is its own ancestor (a UniqueID in a file aliasing an ancestor, or a node set as its own ground):
 * computeBound and traverse recurse until the stack overflows. Setters refuse what would close a
 * cycle (isAncestorOrSelf); traversals and bounds survive one made behind their back (ReentryGuard).
 * Not installed.
 */
#ifndef OSGSHADERFX_CYCLES_H
#define OSGSHADERFX_CYCLES_H 1

#include <osg/Group>
#include <osg/Node>

#include <osg/Notify>

#include <algorithm>
#include <atomic>
#include <set>
#include <string>
#include <vector>

namespace osgShaderFX {
namespace detail {

/// Whether `candidate` is `node` or one of its ancestors, through every parent path; terminates on
/// graphs that already hold cycles.
inline bool isAncestorOrSelf(const osg::Node* candidate, const osg::Node* node)
{
    std::vector<const osg::Node*> open(1, node);
    std::set<const osg::Node*> seen;
    while (!open.empty())
    {
        const osg::Node* n = open.back();
        open.pop_back();
        if (n == candidate) return true;
        if (!seen.insert(n).second) continue;
        for (unsigned int i = 0; i < n->getNumParents(); ++i) open.push_back(n->getParent(i));
    }
    return false;
}

/// Whether `target` is reached going down from `node` (node itself included), through groups' children;
/// terminates on graphs that already hold cycles.
inline bool reaches(const osg::Node* node, const osg::Node* target)
{
    std::vector<const osg::Node*> open(1, node);
    std::set<const osg::Node*> seen;
    while (!open.empty())
    {
        const osg::Node* n = open.back();
        open.pop_back();
        if (n == target) return true;
        if (!n || !seen.insert(n).second) continue;
        if (const osg::Group* g = n->asGroup())
            for (unsigned int i = 0; i < g->getNumChildren(); ++i) open.push_back(g->getChild(i));
    }
    return false;
}

/// Marks an object as being inside a traversal or bound on this thread while it lives; reentered()
/// says whether it already was (a cycle). Other threads' traversals of the same object do not count.
class ReentryGuard
{
public:
    explicit ReentryGuard(const void* object) : _object(object)
    {
        std::vector<const void*>& s = active();
        _reentered = std::find(s.begin(), s.end(), object) != s.end();
        if (!_reentered) s.push_back(object);
    }
    ~ReentryGuard()
    {
        if (!_reentered) active().pop_back();
    }
    ReentryGuard(const ReentryGuard&) = delete;
    ReentryGuard& operator=(const ReentryGuard&) = delete;

    bool reentered() const { return _reentered; }

private:
    static std::vector<const void*>& active()
    {
        thread_local std::vector<const void*> stack;
        return stack;
    }

    const void* _object;
    bool _reentered;
};

/// The warning of a cycle met behind a setter's back, once per object however many traversals meet it
/// (`warned` is the object's own flag): "osgShaderFX::<owner> '<name>': reached again from below itself
/// (a cycle, from aliased UniqueIDs in a file?); <outcome>".
inline void warnCycleOnce(std::atomic<bool>& warned, const char* owner, const std::string& name, const char* outcome)
{
    if (warned.exchange(true)) return;
    OSG_WARN << "osgShaderFX::" << owner << " '" << name << "': reached again from below itself (a cycle, from "
             << "aliased UniqueIDs in a file?); " << outcome << std::endl;
}

} // namespace detail
} // namespace osgShaderFX

#endif
