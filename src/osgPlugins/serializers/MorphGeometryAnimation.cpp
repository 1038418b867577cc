/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include <osgShaderFX/MorphGeometryAnimation.h>

#include <osgDB/ObjectWrapper>
#include <osgDB/Registry>

// osgShaderFX::UpdateMorph holds what osgAnimation::UpdateMorph holds (its TargetNames, read and written by
// osgAnimation's own wrapper, which osgDB loads for the associate) and nothing more: the channels are linked
// again by the animation manager after reading, as osgAnimation's are.
REGISTER_CUSTOM_OBJECT_WRAPPER(osgShaderFX, osgShaderFX_UpdateMorph, new osgShaderFX::UpdateMorph,
                               osgShaderFX::UpdateMorph,
                               "osg::Object osg::Callback osg::NodeCallback osgAnimation::UpdateMorph "
                               "osgShaderFX::UpdateMorph")
{}

namespace {

// Every associate's fields in every layout of the osgShaderFX domain, whatever version OSG's own wrappers
// gave them (MorphGeometry.cpp's NodeFieldsAlways says why this is done once the wrapper is registered).
const struct UpdateMorphFieldsAlways
{
    UpdateMorphFieldsAlways()
    {
        osgDB::ObjectWrapper* wrapper =
            osgDB::Registry::instance()->getObjectWrapperManager()->findWrapper("osgShaderFX::UpdateMorph");
        if (!wrapper) return;
        wrapper->setupAssociatesRevisionsInheritanceIfRequired();
        for (const char* associate : {"osg::Object", "osg::Callback", "osg::NodeCallback", "osgAnimation::UpdateMorph"})
            wrapper->markAssociateAsAdded(associate);
    }
} updateMorphFieldsAlways;

} // namespace
