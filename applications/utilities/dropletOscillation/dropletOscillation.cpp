/*---------------------------------------------------------------------------*\
Application
    dropletOscillation

Description
    postProcess -func dropletOscillation: the extents and the l = 2
    oscillation of a free droplet at each selected time, its period and
    decay rate against Rayleigh and Lamb. What it writes:
    libsrc/functionObjects/DropletOscillation.cpp and
    libsrc/post/droplet/DropletShape.hpp.

Usage
    \verbatim
    dropletOscillation [-case DIR] [-time RANGES | -latestTime] [-noZero] [-cloud NAME]
    \endverbatim
    No entries of its own: reads constant/transportProperties (rho0, nu or
    mu, sigma) and constant/sphProperties (particleSpacing).
\*---------------------------------------------------------------------------*/

#include "functionObjects/postProcess.hpp"

int main(int argc, char* argv[])
{
    return sph::runPostProcessUtility(argc, argv, "dropletOscillation",
        "Extent and l = 2 oscillation of a free droplet against Rayleigh and Lamb:"
        " postProcessing/dropletOscillation/<t0>/dropletOscillation.dat");
}
