/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#ifndef OSGSHADERFX_TESTS_NOTIFYCAPTURE_H
#define OSGSHADERFX_TESTS_NOTIFYCAPTURE_H 1

#include <osg/Notify>
#include <osg/ref_ptr>

#include <string>

namespace osgShaderFX {
namespace test {

/// Collects what osg::notify lets through (see osg::setNotifyLevel) while it lives, so tests
/// can assert that bad input was reported, and by name.
class NotifyCapture
{
public:
    NotifyCapture();
    ~NotifyCapture();
    NotifyCapture(const NotifyCapture&) = delete;
    NotifyCapture& operator=(const NotifyCapture&) = delete;

    const std::string& text() const;
    bool contains(const std::string& part) const { return text().find(part) != std::string::npos; }
    void clear();

private:
    osg::ref_ptr<osg::NotifyHandler> _previous;
    osg::ref_ptr<osg::NotifyHandler> _handler;
};

} // namespace test
} // namespace osgShaderFX

#endif
