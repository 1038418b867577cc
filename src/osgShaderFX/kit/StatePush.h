/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Internal: how an effect hands its state to the cull visitor. An effect's StateSets are made again after a
 * change, never changed once made (a draw thread may still hold one), and pushed at every cull: the variant
 * for the context's GL mode is chosen there, from the context's own osg::State, so one effect serves
 * contexts with and without vertex attribute aliasing at once. Not installed.
 */
#ifndef OSGSHADERFX_STATEPUSH_H
#define OSGSHADERFX_STATEPUSH_H 1

#include <osg/StateSet>
#include <osgUtil/CullVisitor>

namespace osgShaderFX {
namespace detail {

/// Whether the context this cull draws for aliases gl_Vertex & co. to generic attributes (OSG's
/// setUseVertexAttributeAliasing, osg::DisplaySettings' GL3 path): there is no gl_LightSource there.
inline bool usesAliasing(const osgUtil::CullVisitor& cv)
{
    const osg::State* state = const_cast<osgUtil::CullVisitor&>(cv).getState();
    return state && state->getUseVertexAttributeAliasing();
}

/// The StateSets pushed while it lives, popped in reverse when it goes; null ones are skipped.
class ScopedStatePush
{
public:
    explicit ScopedStatePush(osgUtil::CullVisitor& cv) : _cv(cv) {}
    ~ScopedStatePush()
    {
        for (; _pushed > 0; --_pushed) _cv.popStateSet();
    }
    ScopedStatePush(const ScopedStatePush&) = delete;
    ScopedStatePush& operator=(const ScopedStatePush&) = delete;

    void push(osg::StateSet* ss)
    {
        if (!ss) return;
        _cv.pushStateSet(ss);
        ++_pushed;
    }
    /// `both` in every context, then `aliasing` in one that aliases.
    void pushVariant(osg::StateSet* both, osg::StateSet* aliasing)
    {
        push(both);
        if (usesAliasing(_cv)) push(aliasing);
    }

private:
    osgUtil::CullVisitor& _cv;
    unsigned int _pushed = 0;
};

} // namespace detail
} // namespace osgShaderFX

#endif
