/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Internal: the GL objects an effect makes itself (its StateSets, programs, a subgraph the visitors reach
 * only through it). OSG asks a node to resize its per-context buffers (a new context) and to release them
 * (a context closed, a viewer's releaseGLObjects); an effect answers for what it made with one list, so
 * the two can never cover different objects. Not installed.
 */
#ifndef OSGSHADERFX_GLOBJECTS_H
#define OSGSHADERFX_GLOBJECTS_H 1

#include <osg/Object>
#include <osg/State>

#include <vector>

namespace osgShaderFX {
namespace detail {

/// Held while they are forwarded to: a rebuild on another thread may replace them meanwhile.
using GLObjectList = std::vector<osg::ref_ptr<osg::Object>>;

/// Adds `object` unless it is null.
inline void addGLObject(GLObjectList& list, osg::Object* object)
{
    if (object) list.push_back(object);
}

/// The list of the objects given, the null ones left out.
template <class... Objects> GLObjectList glObjectList(Objects*... objects)
{
    GLObjectList list;
    (addGLObject(list, objects), ...);
    return list;
}

inline void resizeGLObjects(const GLObjectList& list, unsigned int maxSize)
{
    for (const osg::ref_ptr<osg::Object>& object : list) object->resizeGLObjectBuffers(maxSize);
}

inline void releaseGLObjects(const GLObjectList& list, osg::State* state)
{
    for (const osg::ref_ptr<osg::Object>& object : list) object->releaseGLObjects(state);
}

} // namespace detail
} // namespace osgShaderFX

/// The two overrides of an effect CLASS derived from the OSG class BASE: BASE's own forwarding, then the list
/// the class's `detail::GLObjectList glObjects() const` gives.
#define SFX_FORWARD_GL_OBJECTS(CLASS, BASE)                                                                            \
    void CLASS::resizeGLObjectBuffers(unsigned int maxSize)                                                            \
    {                                                                                                                  \
        BASE::resizeGLObjectBuffers(maxSize);                                                                          \
        osgShaderFX::detail::resizeGLObjects(glObjects(), maxSize);                                                    \
    }                                                                                                                  \
    void CLASS::releaseGLObjects(osg::State* state) const                                                              \
    {                                                                                                                  \
        BASE::releaseGLObjects(state);                                                                                 \
        osgShaderFX::detail::releaseGLObjects(glObjects(), state);                                                     \
    }

#endif
