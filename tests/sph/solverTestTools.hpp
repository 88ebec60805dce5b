/*---------------------------------------------------------------------------*\
Description
    Small in-memory cases for the solver tests: the five dictionaries the
    solver reads, written as text with a few values to change, and boxes
    of particles on the cubic lattice of particleSetup ((i + 1/2) l0 from
    the box corner).
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/dictionary/Dictionary.hpp"
#include "core/fields/ParticleCloud.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace sph
{
namespace test
{

struct SolverDicts
{
    std::string kernel = "wendlandC2";
    double hRatio = 1.3;
    double l0 = 0.01;
    double rho0 = 1000;
    double nu = 1e-3;
    double sigma = 0;                       // surface tension: off unless > 0
    double surfaceTensionCoefficient = 1.232;
    double wettingFactor = 1;
    std::string surfaceTensionModel = "attraction";
    Vector3 g = Vector3(0, 0, -9.81);
    int nCorrectors = 5;
    double relaxation = 0.5;
    double densityTolerance = 0;
    std::string freeSurface = "compressionOnly";
    std::string periodic;           // body of the periodic dictionary
    std::string solidMotion = "fixed";
    std::string sphSolutionExtra;   // more entries of sphSolution

    static std::string num(double v)
    {
        std::ostringstream os;
        os.precision(17);
        os << v;
        return os.str();
    }
    static std::string vec(const Vector3& v)
    {
        return "(" + num(v.x()) + " " + num(v.y()) + " " + num(v.z()) + ")";
    }

    Dictionary sphSchemes() const
    {
        return Dictionary::fromString
        (
            "kernel " + kernel + "; hRatio " + num(hRatio) + "; neighbourSearch { skin 0.1; }",
            "sphSchemes"
        );
    }
    Dictionary sphSolution() const
    {
        return Dictionary::fromString
        (
            "nCorrectors " + std::to_string(nCorrectors) + "; relaxation "
          + num(relaxation) + "; densityTolerance "
          + num(densityTolerance) + "; freeSurface " + freeSurface + "; "
          + sphSolutionExtra,
            "sphSolution"
        );
    }
    Dictionary transportProperties() const
    {
        return Dictionary::fromString
        (
            "rho0 " + num(rho0) + "; nu " + num(nu) + ";"
          + (sigma > 0 ? " sigma " + num(sigma) + "; surfaceTensionCoefficient "
                         + num(surfaceTensionCoefficient) + "; wettingFactor "
                         + num(wettingFactor) + "; surfaceTensionModel "
                         + surfaceTensionModel + ";" : std::string()),
            "transportProperties"
        );
    }
    Dictionary gravity() const
    {
        return Dictionary::fromString("value " + vec(g) + ";", "g");
    }
    Dictionary sphProperties() const
    {
        std::string text = "particleSpacing " + num(l0) + ";";
        if (!periodic.empty()) text += " periodic { " + periodic + " }";
        text += " solidMotion { type " + solidMotion + "; }";
        return Dictionary::fromString(text, "sphProperties");
    }
};

//- Fill [lo, hi) with particles at lo + (i + 1/2, j + 1/2, k + 1/2) l0.
inline void fillBox(ParticleCloud& cloud, const Vector3& lo, const Vector3& hi,
                    double l0, double rho0, ParticleKind kind,
                    const Vector3& u = Vector3::Zero())
{
    const int nx = int(std::lround((hi.x() - lo.x())/l0));
    const int ny = int(std::lround((hi.y() - lo.y())/l0));
    const int nz = int(std::lround((hi.z() - lo.z())/l0));
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                cloud.push_back(lo + l0*Vector3(i + 0.5, j + 0.5, k + 0.5), u, rho0, kind);
}

//- Water W wide, 3 l0 deep and H high at rest in a tank with 3 wall
//  layers (a full kernel support) below and on both sides.
inline ParticleCloud columnInTank(const SolverDicts& d, double W, double H)
{
    ParticleCloud cloud;
    const double l0 = d.l0;
    fillBox(cloud, Vector3(-3*l0, 0, -3*l0), Vector3(W + 3*l0, 3*l0, 0), l0, d.rho0,
            ParticleKind::solid);
    fillBox(cloud, Vector3(-3*l0, 0, 0), Vector3(0, 3*l0, H + 3*l0), l0, d.rho0,
            ParticleKind::solid);
    fillBox(cloud, Vector3(W, 0, 0), Vector3(W + 3*l0, 3*l0, H + 3*l0), l0, d.rho0,
            ParticleKind::solid);
    fillBox(cloud, Vector3::Zero(), Vector3(W, 3*l0, H), l0, d.rho0, ParticleKind::fluid);
    return cloud;
}

//- A small dam-break-like case: a fluid block in the corner of a tank,
//  periodic in y, so that particles move, lists are rebuilt and particles
//  are re-sorted during the run.
inline ParticleCloud damBreakCloud(const SolverDicts& d)
{
    ParticleCloud cloud;
    const double l0 = d.l0;
    fillBox(cloud, Vector3(-3*l0, 0, -3*l0), Vector3(15*l0, 3*l0, 0), l0, d.rho0,
                  ParticleKind::solid);
    fillBox(cloud, Vector3(-3*l0, 0, 0), Vector3(0, 3*l0, 10*l0), l0, d.rho0,
                  ParticleKind::solid);
    fillBox(cloud, Vector3(12*l0, 0, 0), Vector3(15*l0, 3*l0, 10*l0), l0, d.rho0,
                  ParticleKind::solid);
    fillBox(cloud, Vector3(0, 0, 0), Vector3(5*l0, 3*l0, 8*l0), l0, d.rho0,
                  ParticleKind::fluid);
    return cloud;
}

} // namespace test
} // namespace sph
