/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include <osgShaderFX/MorphGeometryAnimation.h>

#include <osgDB/ObjectWrapper>

// osgShaderFX::UpdateMorph holds what osgAnimation::UpdateMorph holds (its TargetNames, read and written by
// osgAnimation's own wrapper, which osgDB loads for the associate) and nothing more: the channels are linked
// again by the animation manager after reading, as osgAnimation's are. None of the associates is added at a
// later OSG version (OSG 3.6.5's wrappers give them no ADDED_ASSOCIATE), so, unlike a MorphGeometry's
// osg::Node fields (MorphGeometry.cpp), their fields are in every layout of the osgShaderFX domain as they are.
REGISTER_CUSTOM_OBJECT_WRAPPER(osgShaderFX, osgShaderFX_UpdateMorph, new osgShaderFX::UpdateMorph,
                               osgShaderFX::UpdateMorph,
                               "osg::Object osg::Callback osg::NodeCallback osgAnimation::UpdateMorph "
                               "osgShaderFX::UpdateMorph")
{}
