/*---------------------------------------------------------------------------*\
Application
    filmProfile

Description
    postProcess -func filmProfile: the film on a spinning disk against the
    inviscid estimate, at each selected time. What it writes and its
    entries: libsrc/functionObjects/FilmProfile.cpp. With -check the exit
    status is 1 when some time differs by more than the limits.

Usage
    \verbatim
    filmProfile [-case DIR] [-time RANGES | -latestTime] [-noZero] [-check]
    \endverbatim
    Entries from controlDict's functions { filmProfile { ... } } or from
    system/filmProfileDict.
\*---------------------------------------------------------------------------*/

#include "functionObjects/postProcess.hpp"

int main(int argc, char* argv[])
{
    return sph::runPostProcessUtility(argc, argv, "filmProfile",
        "Thickness and velocity of the film on a spinning disk against the inviscid"
        " estimate: postProcessing/filmProfile/<time>/filmProfile.dat");
}
