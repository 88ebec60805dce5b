/*---------------------------------------------------------------------------*\
Description
    The physical constants of a case, read in one place for the solver and
    every post-processor: the particle spacing l0 (constant/sphProperties),
    gravity and its ramp time (constant/g), rho0, the kinematic viscosity
    (nu, or mu/rho0) and the surface tension sigma
    (constant/transportProperties), the rotational periodic pair of a
    sector case (sphProperties' `periodic`, PeriodicTransform.hpp) and the
    disk: the walls' rigid rotation (`solidMotion { type rigidRotation; }`,
    its axis, centre and speed). Errors
    are sph::IOError naming the file, line and keyword.

Usage
    \verbatim
    const sph::CaseConstants c = sph::readCaseConstants(caseDir);
    c.l0; c.g; c.rho0; c.nu; c.sigma;
    // from dictionaries already read (the solver):
    const auto c = sph::CaseConstants::read(sphProperties, transportProperties, &g);
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/dictionary/Dictionary.hpp"
#include "core/primitives/types.hpp"
#include "sph/boundaries/PeriodicTransform.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace sph
{

struct CaseConstants
{
    scalar l0 = 0;                      // particleSpacing [m], > 0
    Vector3 g = Vector3::Zero();        // [m/s^2]
    scalar gravityRampTime = 0;         // [s], 0: none
    scalar rho0 = 0;                    // [kg/m^3], > 0
    scalar nu = 0;                      // [m^2/s]: nu, or mu/rho0
    scalar sigma = 0;                   // [N/m], 0: no surface tension
    //- The rotational periodic pair (the sector's sides), if any.
    std::optional<PeriodicPair> sector;

    struct Rotation
    {
        Vector3 centre;
        Vector3 axis;                   // unit
        scalar omega;                   // [rad/s]
    };
    //- The solid particles' rigid rotation (the disk), if they turn.
    std::optional<Rotation> disk;

    //- g null: no gravity. The solver needs exactly one of nu and mu; a
    //  post-processor (viscosityRequired false) takes neither as 0.
    static CaseConstants read(const Dictionary& sphProperties,
                              const Dictionary& transportProperties, const Dictionary* g,
                              bool viscosityRequired = true);
};

//- From the case's files, for a post-processor: constant/g is optional
//  (zero gravity when absent), and so are nu and mu.
CaseConstants readCaseConstants(const std::filesystem::path& caseDir);

//- sigma of the case's transportProperties, for an analysis whose theory
//  needs it (`what`, in the error at the keyword when it is absent or 0).
scalar readSurfaceTension(const std::filesystem::path& caseDir, const std::string& what);

} // namespace sph
