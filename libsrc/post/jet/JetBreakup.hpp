/*---------------------------------------------------------------------------*\
Description
    The capillary break-up of a liquid jet periodic along its axis
    (Rayleigh-Plateau): drops, neck radius, the amplitude of one mode of
    the radius profile, its growth rate and Rayleigh's inviscid theory.

    The jet is the fluid particles; the axis is the separation vector of a
    translational periodic pair, of length L (constant/sphProperties), and
    s = (x - x_A) . e, taken modulo L, the axial coordinate from the
    pair's side A.

    Radius profile. The axis is cut into n = round(L/l0) slices of width
    dz = L/n; each particle is shared between the two nearest slice
    centres (cloud in cell, so a particle moving along the axis changes
    the profile smoothly), and a slice holding the particle count N_j
    stands for the volume N_j l0^3 (one particle per l0^3, the set-up
    lattice's). Its radius is that of the disk of this volume,
    r_j = sqrt(N_j l0^3/(pi dz)): it needs no centre line, and a drop that
    has drifted off the axis still counts. The neck radius is min_j r_j
    (0 once the jet has pinched), the bulge max_j r_j, the mean radius
    R = sqrt(N l0^3/(pi L)).

    Mode amplitude. For the mode of n waves along L (k = 2 pi n/L) the
    relative amplitude of the profile is a = 2 |sum_j r_j exp(-i k s_j)|/
    sum_j r_j: r = R (1 + eps cos(k s + phi)) gives a = eps.

    Drops. The fluid particles are clustered (ClusterFinder, linking length
    b) with the periodic image along the axis, so a structure that crosses
    the periodic ends is one. Structures of fewer than minDropParticles
    are stray. A structure still joined to its own periodic image is the
    unbroken jet, not a drop: it is recognised by its axial footprint,
    the sorted s of its particles: a structure is finite (a drop) when the
    largest gap between consecutive s round the period is at least b,
    since no link can then cross that gap. (One whose two ends have just
    separated but still overlap along the axis counts as unbroken until
    they are b apart.) The jet has broken up when no unbroken structure is
    left. A drop of fewer than a quarter of the particles of one
    fastest-mode wavelength (N lambda_opt/L) is a satellite; the others
    are the main drops, the ones the fastest mode predicts.

    Theory (Rayleigh 1879, inviscid): a mode of wave number k on a jet of
    radius R grows at omega with
        omega^2 = sigma/(rho R^3) x I1(x)/I0(x) (1 - x^2),   x = k R < 1,
    fastest at x = 0.6970 with omega = 0.3433 sqrt(sigma/(rho R^3)),
    wavelength 2 pi R/0.697 = 9.01 R: L/lambda_opt drops per length L.

    Growth-rate fit: least squares of ln a against t over the first
    contiguous run of samples with a inside fitRange (before break-up).
    Released from rest, linear theory gives a = a0 cosh(omega t), whose
    log slope approaches omega only after a few 1/omega: the range should
    start a few times above the initial amplitude (a fit from 5 a0 on
    reads omega within 1 %).

Usage
    system/jetBreakupDict (every entry optional):
    \verbatim
    periodicPair        axis;       // the translational pair along the jet
                                    //   (default: the only one)
    linkingLength       1.5;        // b [l0], > 1
    minDropParticles    20;         // smaller structures are stray
    waves               4;          // the mode followed (default: round(L/lambda_opt))
    fitRange            (0.1 0.4);  // relative amplitudes of the linear phase
    \endverbatim
    In code:
    \verbatim
    sph::JetBreakupSettings s = sph::JetBreakupSettings::read(dict, sphProperties, l0);
    s.placeSideA(sphProperties, fluidPositions);   // the first time's
    sph::JetBreakupAnalyser jet(s);
    const sph::JetState& state = jet.analyse(fluidPositions);   // state.drops, state.amplitude
    sph::GrowthFit fit = sph::fitGrowthRate(times, amplitudes, 0.1, 0.4, breakupIndex);
    sph::rayleighGrowthRate(sigma, rho0, R, k*R);
    \endverbatim
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/primitives/types.hpp"
#include "post/clusters/ClusterFinder.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace sph
{

class Dictionary;

//- Fastest-growing x = k R of the inviscid theory.
constexpr scalar rayleighFastestKR = 0.697;

//- omega [1/s] of the inviscid dispersion relation at x = k R; 0 for x >= 1
//  (stable).
scalar rayleighGrowthRate(scalar sigma, scalar rho, scalar R, scalar kR);

struct JetBreakupSettings
{
    scalar l0 = 0;
    std::string pair;                   // the periodic pair's name
    Vector3 axis = Vector3::UnitX();    // unit
    Vector3 sideA = Vector3::Zero();    // a point of the pair's side A (placeSideA)
    scalar length = 0;                  // L [m]
    scalar linkingLength = 1.5;         // [l0]
    std::size_t minDropParticles = 20;
    int waves = 0;                      // 0: round(L/lambda_opt), set by the first analysis
    scalar fitLow = 0.1;
    scalar fitHigh = 0.4;

    //- From system/jetBreakupDict and constant/sphProperties (the periodic
    //  pair's axis and length). Throws IOError on a bad entry or a case
    //  without a translational pair.
    static JetBreakupSettings read(const Dictionary& dict, const Dictionary& sphProperties,
                                   scalar l0);

    //- Side A of the pair placed from `positions` as the solver places it:
    //  apart from read, since the entries are read before the first
    //  particles are seen (a function object's).
    void placeSideA(const Dictionary& sphProperties, const std::vector<Vector3>& positions);
};

struct JetState
{
    std::size_t particles = 0;          // fluid
    scalar meanRadius = 0;              // R [m]
    std::vector<scalar> profile;        // r_j [m]
    scalar neckMin = 0;                 // [m]
    scalar neckMax = 0;                 // [m]
    scalar amplitude = 0;               // relative, of the mode followed
    std::size_t structures = 0;         // with >= minDropParticles
    std::size_t drops = 0;              // finite structures among them
    std::size_t satellites = 0;         // drops below a quarter of a wavelength's particles
    std::size_t mainDrops() const { return drops - satellites; }
    bool intact = false;                // a structure still spans the period
    std::vector<std::size_t> dropParticles;     // per drop, largest first
};

//- s_j of the profile's slices.
std::vector<scalar> sliceCentres(scalar length, std::size_t slices);

//- Relative amplitude 2 |sum r_j exp(-i k s_j)|/sum r_j of the mode of
//  `waves` wavelengths along the profile's period (slices centred at
//  (j + 1/2) L/n). 0 for an all-zero profile.
scalar modeAmplitude(const std::vector<scalar>& profile, int waves);

class JetBreakupAnalyser
{
public:
    explicit JetBreakupAnalyser(const JetBreakupSettings& settings);

    //- The state of the points (the jet's particles). Throws sph::Error
    //  when there are none.
    const JetState& analyse(const std::vector<Vector3>& points);

    const JetBreakupSettings& settings() const { return s_; }

private:
    JetBreakupSettings s_;
    std::size_t slices_;
    ClusterFinder finder_;
    JetState state_;
    std::vector<scalar> axial_;
    std::vector<std::vector<scalar>> footprint_;   // per cluster, its s
    std::vector<std::size_t> clusterSize_;
};

struct GrowthFit
{
    bool valid = false;                 // at least 3 samples in the range
    scalar rate = 0;                    // [1/s]
    scalar tStart = 0;
    scalar tEnd = 0;
    std::size_t samples = 0;
};

//- ln a = c + rate t over the first contiguous run of samples with
//  lo <= a <= hi among the first `count` samples.
GrowthFit fitGrowthRate(const std::vector<scalar>& t, const std::vector<scalar>& a,
                        scalar lo, scalar hi, std::size_t count);

} // namespace sph
