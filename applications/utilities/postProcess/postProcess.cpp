/*---------------------------------------------------------------------------*\
Application
    postProcess

Description
    Runs function objects on written time folders: those of controlDict's
    `functions { }`, or the ones named by -func (libsrc/functionObjects).
    The same objects run during a solve when they are listed in
    controlDict; `sphFoam -postProcess` is this application.

Usage
    \verbatim
    postProcess [-case DIR] [-time RANGES | -latestTime] [-noZero] [-cloud NAME]
                [-func NAME ...] [-check]
    \endverbatim
\*---------------------------------------------------------------------------*/

#include "functionObjects/postProcess.hpp"

int main(int argc, char* argv[])
{
    sph::Application app("postProcess",
        "Run function objects (controlDict's functions, or -func NAME) on written times");
    sph::addPostProcessOptions(app);
    return app.run(argc, argv, [](sph::Application& a) { sph::postProcess(a); });
}
