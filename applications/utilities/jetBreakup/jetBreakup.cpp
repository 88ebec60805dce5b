/*---------------------------------------------------------------------------*\
Application
    jetBreakup

Description
    postProcess -func jetBreakup: the drops, the neck and the mode growth
    of a liquid jet periodic along its axis at each selected time, against
    Rayleigh's inviscid theory. What it writes and its entries:
    libsrc/functionObjects/JetBreakup.cpp and libsrc/post/jet/JetBreakup.hpp.
    With -check the exit status is 1 unless, at the last selected time, the
    jet has broken up into L/lambda_opt main drops within 25 %.

Usage
    \verbatim
    jetBreakup [-case DIR] [-time RANGES | -latestTime] [-noZero] [-cloud NAME] [-check]
    \endverbatim
    Entries (all optional) from controlDict's functions { jetBreakup { ... } }
    or from system/jetBreakupDict.
\*---------------------------------------------------------------------------*/

#include "functionObjects/postProcess.hpp"

int main(int argc, char* argv[])
{
    return sph::runPostProcessUtility(argc, argv, "jetBreakup",
        "Drops, neck radius and mode growth of a periodic liquid jet against Rayleigh:"
        " postProcessing/jetBreakup/<t0>/jetBreakup.dat");
}
