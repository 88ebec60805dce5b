/*---------------------------------------------------------------------------*\
Application
    ligamentCount

Description
    postProcess -func ligamentCount: the ligaments in the analysis window,
    the drops and their sizes of the liquid flying off a rotating disk, at
    each selected time. What it writes and its entries:
    libsrc/functionObjects/LigamentCount.cpp and
    libsrc/post/ligaments/LigamentCount.hpp.

Usage
    \verbatim
    ligamentCount [-case DIR] [-time RANGES | -latestTime] [-noZero] [-cloud NAME]
    \endverbatim
    Entries from controlDict's functions { ligamentCount { ... } } or from
    system/ligamentCountDict.
\*---------------------------------------------------------------------------*/

#include "functionObjects/postProcess.hpp"

int main(int argc, char* argv[])
{
    return sph::runPostProcessUtility(argc, argv, "ligamentCount",
        "Ligaments and drops of the liquid off a rotating disk:"
        " postProcessing/ligamentCount/<t0>/ligamentCount.dat and per-time drop sizes");
}
