/*---------------------------------------------------------------------------*\
Application
    hydrostaticCheck

Description
    postProcess -func hydrostaticCheck: how far the liquid of a tank is
    from rest (largest speed, density error, flatness of the free surface)
    at each selected time. What it writes and its entries:
    libsrc/functionObjects/HydrostaticCheck.cpp. With -check the exit
    status is 1 when any selected time exceeds any of the limits
    (-latestTime: the latest one; -time 0.1: every time from 0.1 on, e.g.
    after a gravity ramp).

Usage
    \verbatim
    hydrostaticCheck [-case DIR] [-time RANGES | -latestTime] [-noZero] [-cloud NAME] [-check]
    \endverbatim
    Entries from controlDict's functions { hydrostaticCheck { ... } } or
    from system/hydrostaticCheckDict (optional, every entry optional).
\*---------------------------------------------------------------------------*/

#include "functionObjects/postProcess.hpp"

int main(int argc, char* argv[])
{
    return sph::runPostProcessUtility(argc, argv, "hydrostaticCheck",
        "Speed, density error and free-surface flatness of a liquid at rest:"
        " postProcessing/hydrostaticCheck/<t0>/hydrostaticCheck.dat");
}
