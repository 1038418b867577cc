/* osgShaderFX - OpenSceneGraph NodeKit, MIT licence (see LICENSE). */
#include "NotifyCapture.h"

namespace osgShaderFX {
namespace test {

namespace {

class CollectingHandler : public osg::NotifyHandler
{
public:
    void notify(osg::NotifySeverity severity, const char* message) override
    {
        if (message) text += message;
        (void)severity;
    }
    std::string text;
};

} // namespace

NotifyCapture::NotifyCapture() : _previous(osg::getNotifyHandler()), _handler(new CollectingHandler)
{
    osg::setNotifyHandler(_handler.get());
}

NotifyCapture::~NotifyCapture()
{
    osg::setNotifyHandler(_previous.get());
}

const std::string& NotifyCapture::text() const
{
    return static_cast<CollectingHandler*>(_handler.get())->text;
}

void NotifyCapture::clear()
{
    static_cast<CollectingHandler*>(_handler.get())->text.clear();
}

} // namespace test
} // namespace osgShaderFX
