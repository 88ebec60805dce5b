/*---------------------------------------------------------------------------*\
Description
    Ligaments and drops of the liquid flying off a rotating disk: the
    count of the paper's Fig. 3 (ligaments in a 2 pi/10 window over time)
    and the drop sizes.

    Liquid is the fluid particles (kind 0); solid and inflow particles are
    not. r is the distance from the disk axis, R the rim radius, b the
    linking length, all structures are found by ClusterFinder (points
    closer than b are linked), across the sector's periodic sides by the
    rotation of constant/sphProperties (a structure crossing a side is one
    structure).

    1. Structures: the liquid is clustered as a whole. A structure that
       holds a particle on the disk (r <= R) is attached: the film with
       its rim and everything hanging from it. A structure with no
       particle on the disk is detached: a drop when it has at least
       minDropParticles particles, else stray (not counted).
    2. Ligaments: the film past the edge may form a continuous rim round
       the whole sector that touches every ligament, so the attached
       structures are not split there. Instead only their particles
       beyond the cut radius R_cut = R + cutDistance l0 are clustered
       again; every such cluster is joined to the rest of its structure
       through a particle inside R_cut (the structure is connected), so it
       is attached, and it is a ligament when its tip (its largest r)
       reaches more than minLength l0 beyond R_cut. A thin rim inside
       R_cut therefore does not merge the ligaments; shorter bumps are
       counted as film.
    3. A ligament's angular position is that of its root: the mean
       position of its particles within b of the cut (R_cut < r <= R_cut
       + b), angles measured right-handed about the axis from the
       referenceDirection (as particleSetup's angleRange). Positions of a
       structure that crosses a periodic side are first brought next to
       its first particle by whole sector rotations, so means are taken
       over one connected piece.
    4. Window: the pattern repeats every sector angle theta, so a
       ligament at angle phi has copies at phi + k theta; the window
       [windowStart, windowStart + windowAngle) counts every copy inside
       it. A window larger than the sector (2 pi/10 with a 2 pi/40 sector)
       thus counts the periodic copies; a window equal to the sector
       counts each ligament once wherever it starts. Without rotational
       periodicity theta is 360 deg.
    5. Drops: equivalent diameter d = (6 V/pi)^(1/3) with V = N m/rho0 =
       N l0^3, the volume that N particles of particleSetup's mass rho0
       l0^3 have at the reference density (the solver's lattice-normalised
       mass is 1 % lower, d 0.3 % lower); mean d10 = sum d/n, Sauter
       d32 = sum d^3/sum d^2 (NaN without drops).

    Per particle, `structure` is -1 (not liquid, or stray), 0 (film),
    1..nL (ligaments), nL+1..nL+nD (drops), and `structureType` -1 (not
    liquid), 0 film, 1 ligament, 2 drop, 3 stray.

Usage
    system/ligamentCountDict, or the ligamentCount entry of controlDict's
    functions (every entry optional):
    \verbatim
    rpm                 2500;       // disk speed, for t/T (T = 60/rpm); default:
                                    // the walls' rigidRotation in sphProperties
    axis                (0 0 1);    // default: periodic rotationAxis, else (0 0 1)
    centre              (0 0 0);    // default: periodic rotationCentre, else (0 0 0)
    referenceDirection  (1 0 0);    // angle 0
    rimRadius           0.035;      // R [m]; default: outer edge of the solid
                                    //   particles (largest r + l0/2)
    cutDistance         2;          // [l0]: R_cut = R + cutDistance l0
    linkingLength       1.5;        // b [l0], > 1
    minLength           3;          // [l0]: a ligament's tip is beyond R_cut + minLength l0
    minDropParticles    4;          // fewer is stray
    windowAngle         36;         // [deg] Theta_w, 2 pi/10 as in the paper
    windowStart         0;          // [deg]
    dropSizeHistogram
    {
        bins            20;
        maxDiameter     10;         // [l0]; larger drops are counted apart
    }
    writeFields         yes;        // structure, structureType into the time folders
    \endverbatim
    The sector angle and its rotation come from constant/sphProperties
    (`periodic { <name> { transformType rotational; rotationAxis;
    rotationCentre; rotationAngle; } }`); translational pairs are not
    linked across.
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/dictionary/Dictionary.hpp"
#include "core/fields/ParticleCloud.hpp"
#include "post/clusters/ClusterFinder.hpp"
#include "sph/boundaries/PeriodicTransform.hpp"

#include <cstddef>
#include <optional>
#include <vector>

namespace sph
{

struct LigamentCountSettings
{
    scalar l0 = 0;
    scalar rpm = 0;
    Vector3 axis = Vector3::UnitZ();
    Vector3 centre = Vector3::Zero();
    Vector3 referenceDirection = Vector3::UnitX();
    scalar rimRadius = 0;           // [m]; 0: from the solid particles
    scalar cutDistance = 2;         // [l0]
    scalar linkingLength = 1.5;     // [l0]
    scalar minLength = 3;           // [l0]
    int minDropParticles = 4;
    scalar windowAngle = 36;        // [deg]
    scalar windowStart = 0;         // [deg]
    int histogramBins = 20;
    scalar histogramMaxDiameter = 10;   // [l0]
    bool writeFields = false;

    //- The sector: angle [deg] (360: not periodic) and the rotation by it.
    scalar sectorAngle = 360;
    bool periodic = false;
    RigidTransform sectorRotation;

    //- Read ligamentCountDict and the periodic sides of sphProperties;
    //  diskRpm, the walls' speed, is the default of `rpm`. IOError on a
    //  bad value, naming file, line and keyword.
    static LigamentCountSettings read(const Dictionary& dict,
                                      const Dictionary& sphProperties, scalar l0,
                                      std::optional<scalar> diskRpm = std::nullopt);
};

struct Ligament
{
    std::size_t particles = 0;
    scalar rootAngle = 0;       // [deg] in [0, 360)
    scalar protrusion = 0;      // tip radius - R [m]
};

struct Drop
{
    std::size_t particles = 0;
    scalar diameter = 0;        // [m]
    Vector3 centroid = Vector3::Zero();
    scalar radius = 0;          // of the centroid [m]
    scalar angle = 0;           // of the centroid [deg] in [0, 360)
};

struct DropSizeHistogram
{
    std::vector<scalar> edges;              // bins + 1 [m]
    std::vector<std::size_t> counts;        // per bin
    std::size_t beyond = 0;                 // drops larger than edges.back()
};

struct StructureCount
{
    scalar rimRadius = 0;
    scalar cutRadius = 0;
    std::size_t liquidParticles = 0;
    std::size_t filmParticles = 0;
    std::size_t strayParticles = 0;
    std::size_t strayStructures = 0;
    std::vector<Ligament> ligaments;
    std::vector<Drop> drops;
    std::size_t ligamentsInWindow = 0;
    scalar meanDiameter = 0;        // [m], NaN without drops
    scalar sauterDiameter = 0;      // [m], NaN without drops
    DropSizeHistogram histogram;
    //- Per particle of the cloud (see Description).
    std::vector<label> structure;
    std::vector<label> structureType;
};

//- Copies at phi + k sectorAngle of the angles [deg] inside the window
//  [windowStart, windowStart + windowAngle).
std::size_t countInWindow(const std::vector<scalar>& anglesDeg, scalar sectorAngle,
                          scalar windowStart, scalar windowAngle);

//- bins equal bins over [0, maxDiameter] [m].
DropSizeHistogram dropSizeHistogram(const std::vector<Drop>& drops, int bins,
                                    scalar maxDiameter);

class LigamentCounter
{
public:
    explicit LigamentCounter(const LigamentCountSettings& settings);

    //- Ligaments and drops of a cloud. Throws sph::Error when rimRadius is
    //  not set and the cloud has no solid particles to take it from, or
    //  when the sector is narrower at the rim than two linking lengths.
    const StructureCount& analyse(const ParticleCloud& cloud);

    //- Seconds the last analyse() spent clustering (both passes).
    double clusteringSeconds() const { return clusteringSeconds_; }

private:
    LigamentCountSettings s_;
    Vector3 e1_, e2_;               // the angle's frame about the axis
    ClusterFinder finder_;
    StructureCount result_;
    double clusteringSeconds_ = 0;

    // Scratch, kept between times
    std::vector<std::size_t> liquid_;       // cloud index of each liquid particle
    std::vector<Vector3> points_;
    std::vector<scalar> radius_;            // r of each liquid particle
    std::vector<label> structureOf_;        // pass 1 cluster of each liquid particle
    std::vector<std::size_t> outer_;        // liquid index of each pass 2 point
    std::vector<Vector3> outerPoints_;

    scalar radiusOf(const Vector3& x) const;
    scalar angleOf(const Vector3& x) const;     // [deg] in (-180, 180]
    //- x rotated by whole sectors to the copy nearest the angle ref [deg].
    Vector3 nearestCopy(const Vector3& x, scalar ref) const;
};

} // namespace sph
