/*---------------------------------------------------------------------------*\
Application
    sessileDrop

Description
    postProcess -func sessileDrop: the height, wetted radius, contact angle
    and first-layer share of a drop on a flat wall at each selected time,
    against Young-Dupre. What it writes and its entries:
    libsrc/functionObjects/SessileDrop.cpp and
    libsrc/post/droplet/SessileDrop.hpp.

Usage
    \verbatim
    sessileDrop [-case DIR] [-time RANGES | -latestTime] [-noZero] [-cloud NAME]
    \endverbatim
    Entries (the wall plane) from controlDict's functions
    { sessileDrop { ... } } or from system/sessileDropDict.
\*---------------------------------------------------------------------------*/

#include "functionObjects/postProcess.hpp"

int main(int argc, char* argv[])
{
    return sph::runPostProcessUtility(argc, argv, "sessileDrop",
        "Height, wetted radius, contact angle and first-layer share of a drop on a flat wall,"
        " against Young-Dupre: postProcessing/sessileDrop/<t0>/sessileDrop.dat");
}
