/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE).
 *
 * Test harness: what a StateSet's uniforms hold, to show that a setter called after realize never
 * changes a STATIC uniform in place (a DrawThreadPerContext draw thread may be reading it): a value
 * that changes must be in a DYNAMIC uniform, or in a new uniform object.
 */
#ifndef OSGSHADERFX_TESTS_UNIFORMSNAPSHOT_H
#define OSGSHADERFX_TESTS_UNIFORMSNAPSHOT_H 1

#include <osg/StateSet>
#include <osg/Uniform>

#include <catch2/catch.hpp>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace osgShaderFX {
namespace test {

/// Each uniform object of a StateSet with its values.
using UniformSnapshot = std::map<const osg::Uniform*, std::vector<double>>;

inline UniformSnapshot snapshotUniforms(const osg::StateSet* ss)
{
    UniformSnapshot snapshot;
    if (!ss) return snapshot;
    for (const auto& entry : ss->getUniformList())
    {
        const osg::Uniform* u = entry.second.first.get();
        std::vector<double> values;
        if (u->getFloatArray())
            for (unsigned int i = 0; i < u->getFloatArray()->size(); ++i) values.push_back((*u->getFloatArray())[i]);
        if (u->getIntArray())
            for (unsigned int i = 0; i < u->getIntArray()->size(); ++i) values.push_back((*u->getIntArray())[i]);
        snapshot[u] = values;
    }
    return snapshot;
}

/// The names of the uniforms in both snapshots (the same objects) whose values changed while STATIC.
inline std::vector<std::string> changedInPlaceWhileStatic(const UniformSnapshot& before, const UniformSnapshot& after)
{
    std::vector<std::string> names;
    for (const auto& a : after)
    {
        const auto b = before.find(a.first);
        if (b != before.end() && b->second != a.second && a.first->getDataVariance() != osg::Object::DYNAMIC)
            names.push_back(a.first->getName());
    }
    return names;
}

/// Calls each setter on `object` in turn and checks that no uniform of `state(object)` (the state the
/// next cull pushes) that was there before changed its value in place while STATIC.
template <class T>
void checkSettersChangeNoStaticUniform(T& object, const std::function<const osg::StateSet*(T&)>& state,
                                       const std::vector<std::pair<const char*, std::function<void(T&)>>>& setters)
{
    for (const auto& setter : setters)
    {
        INFO(setter.first);
        const UniformSnapshot before = snapshotUniforms(state(object));
        REQUIRE_FALSE(before.empty());
        setter.second(object);
        const std::vector<std::string> changed = changedInPlaceWhileStatic(before, snapshotUniforms(state(object)));
        INFO("changed in place: " << (changed.empty() ? std::string("none") : changed.front()));
        CHECK(changed.empty());
    }
}

} // namespace test
} // namespace osgShaderFX

#endif
