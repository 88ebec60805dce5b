/*---------------------------------------------------------------------------*\
Application
    channelProfile

Description
    postProcess -func channelProfile: the velocity profile across a channel
    against the start-up Poiseuille or Couette series solution of Morris,
    Fox & Zhu (1997), at each selected time after 0. What it writes and its
    entries: libsrc/functionObjects/ChannelProfile.cpp. With -check the
    exit status is 1 when the relative L2 error of the latest selected
    time exceeds maxRelativeL2.

Usage
    \verbatim
    channelProfile [-case DIR] [-time RANGES | -latestTime] [-noZero] [-cloud NAME] [-check]
    \endverbatim
    Entries from controlDict's functions { channelProfile { ... } } or from
    system/channelProfileDict.
\*---------------------------------------------------------------------------*/

#include "functionObjects/postProcess.hpp"

int main(int argc, char* argv[])
{
    return sph::runPostProcessUtility(argc, argv, "channelProfile",
        "Velocity profile across a channel against the start-up Poiseuille or"
        " Couette series solution: postProcessing/channelProfile/");
}
