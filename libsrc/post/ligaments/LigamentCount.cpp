#include "post/ligaments/LigamentCount.hpp"

#include "core/error/error.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace sph
{

namespace
{

constexpr scalar degree = pi/180;

//- Angle [deg] wrapped into [0, 360).
scalar wrap360(scalar a)
{
    const scalar w = std::fmod(a, 360.0);
    return w < 0 ? w + 360 : (w >= 360 ? 0 : w);
}

//- Angle [deg] wrapped into [-180, 180).
scalar wrap180(scalar a)
{
    return wrap360(a + 180) - 180;
}

//- An optional scalar entry that must be > lo (strictly).
scalar positiveOrDefault(const Dictionary& dict, const std::string& key, scalar deflt,
                         scalar lo, const std::string& why)
{
    if (!dict.found(key)) return deflt;
    const scalar v = dict.get<double>(key);
    if (!(v > lo))
    {
        std::ostringstream msg;
        msg << "expected a value > " << lo << why << ", found " << v;
        dict.fail(key, msg.str());
    }
    return v;
}

//- Fails unless the dictionary's axis and centre describe the line of the
//  periodic rotation: the window's copies are rotations about that line.
void checkSameLine(const Dictionary& dict, const Vector3& axis, const Vector3& centre,
                   const Vector3& rotationAxis, const Vector3& rotationCentre)
{
    const scalar tol = 1e-9;
    if (axis.cross(rotationAxis).norm() > tol)
    {
        dict.fail("axis", "the disk axis must be the rotationAxis of the periodic"
                  " sides in constant/sphProperties");
    }
    const Vector3 d = centre - rotationCentre;
    if ((d - d.dot(rotationAxis)*rotationAxis).norm() > tol*std::max(1.0, d.norm()))
    {
        dict.fail("centre", "the disk centre must lie on the rotation axis of the"
                  " periodic sides in constant/sphProperties (rotationCentre)");
    }
}

} // namespace

LigamentCountSettings LigamentCountSettings::read
(
    const Dictionary& dict,
    const Dictionary& sphProperties,
    scalar l0,
    std::optional<scalar> diskRpm
)
{
    LigamentCountSettings s;
    s.l0 = l0;

    // The periodic rotation, from the rotational pair.
    Vector3 rotationAxis = Vector3::UnitZ();
    Vector3 rotationCentre = Vector3::Zero();
    if (const std::optional<PeriodicPair> pair = readRotationalPair(sphProperties))
    {
        rotationAxis = pair->axis;
        rotationCentre = pair->centre;
        s.sectorAngle = pair->angle/degree;
        s.periodic = true;
        s.sectorRotation = pair->forward;
    }

    if (!diskRpm && !dict.found("rpm"))
    {
        dict.fail("rpm", "the disk speed (for t/T) is needed: give rpm, or turn the walls"
                  " with solidMotion { type rigidRotation; } in constant/sphProperties");
    }
    s.rpm = diskRpm && !dict.found("rpm") ? *diskRpm : dict.get<double>("rpm");
    if (!(s.rpm > 0)) dict.fail("rpm", "expected the disk speed in rpm, > 0");

    s.axis = dict.getOrDefault<Vector3>("axis", rotationAxis);
    if (!(s.axis.norm() > 0)) dict.fail("axis", "the axis must not be the zero vector");
    s.axis.normalize();
    s.centre = dict.getOrDefault<Vector3>("centre", rotationCentre);
    if (s.periodic) checkSameLine(dict, s.axis, s.centre, rotationAxis, rotationCentre);

    s.referenceDirection = dict.getOrDefault<Vector3>("referenceDirection", Vector3::UnitX());
    const Vector3 inPlane = s.referenceDirection - s.referenceDirection.dot(s.axis)*s.axis;
    if (!(inPlane.norm() > 1e-9*s.referenceDirection.norm()))
    {
        dict.fail("referenceDirection", "must not be parallel to the axis: it is the"
                  " direction of angle 0 about the axis");
    }

    s.rimRadius = positiveOrDefault(dict, "rimRadius", 0, 0, " [m]");
    if (dict.found("cutDistance"))
    {
        s.cutDistance = dict.getScalarInRange("cutDistance", 0, std::nullopt);
    }
    s.linkingLength = positiveOrDefault(dict, "linkingLength", s.linkingLength, 1,
        " (in l0): neighbours on the lattice are l0 apart and must link");
    s.minLength = positiveOrDefault(dict, "minLength", s.minLength, 0, " (in l0)");
    s.minDropParticles = dict.getOrDefault<int>("minDropParticles", s.minDropParticles);
    if (s.minDropParticles < 1)
    {
        dict.fail("minDropParticles", "expected at least 1 particle");
    }
    if (dict.found("windowAngle"))
    {
        s.windowAngle = dict.get<double>("windowAngle");
        if (!(s.windowAngle > 0 && s.windowAngle <= 360))
        {
            dict.fail("windowAngle", "expected a window angle in (0, 360] degrees");
        }
    }
    s.windowStart = dict.getOrDefault<double>("windowStart", s.windowStart);
    if (const Dictionary* h = dict.findDict("dropSizeHistogram"))
    {
        s.histogramBins = h->getOrDefault<int>("bins", s.histogramBins);
        if (s.histogramBins < 1) h->fail("bins", "expected at least 1 bin");
        s.histogramMaxDiameter =
            positiveOrDefault(*h, "maxDiameter", s.histogramMaxDiameter, 0, " (in l0)");
    }
    s.writeFields = dict.getOrDefault<bool>("writeFields", s.writeFields);

    if (s.periodic && s.rimRadius > 0)
    {
        // The images of one rotation link only neighbouring sectors.
        const scalar arc = s.rimRadius*s.sectorAngle*degree;
        if (!(arc > 2*s.linkingLength*l0))
        {
            dict.fail("linkingLength", "the sector is narrower at the rim than two"
                      " linking lengths: structures would link to their own copies");
        }
    }
    return s;
}

std::size_t countInWindow
(
    const std::vector<scalar>& anglesDeg,
    scalar sectorAngle,
    scalar windowStart,
    scalar windowAngle
)
{
    // windowAngle = q sectors + a remainder w: every ligament has q copies
    // in the window, and one more when it lies within w of the start. A
    // whole number of sectors (to rounding) has no remainder, so a ligament
    // on the window's edge is not counted once too few or too many.
    const scalar tol = 1e-9;
    const scalar q = std::floor(windowAngle/sectorAngle + tol);
    scalar w = windowAngle - q*sectorAngle;
    if (w < tol*sectorAngle) w = 0;
    std::size_t count = 0;
    for (const scalar phi : anglesDeg)
    {
        scalar u = std::fmod(phi - windowStart, sectorAngle);
        if (u < 0) u += sectorAngle;
        count += std::size_t(q) + (u < w ? 1 : 0);
    }
    return count;
}

DropSizeHistogram dropSizeHistogram(const std::vector<Drop>& drops, int bins,
                                    scalar maxDiameter)
{
    if (bins < 1 || !(maxDiameter > 0))
    {
        throw Error("drop-size histogram: expected bins >= 1 and maxDiameter > 0");
    }
    DropSizeHistogram h;
    h.edges.resize(std::size_t(bins) + 1);
    for (int k = 0; k <= bins; ++k) h.edges[k] = maxDiameter*k/bins;
    h.counts.assign(std::size_t(bins), 0);
    for (const Drop& d : drops)
    {
        if (d.diameter > maxDiameter)
        {
            ++h.beyond;
            continue;
        }
        const int k = std::min(bins - 1, int(d.diameter/maxDiameter*bins));
        ++h.counts[std::size_t(k)];
    }
    return h;
}

LigamentCounter::LigamentCounter(const LigamentCountSettings& settings)
:
    s_(settings)
{
    const Vector3& a = s_.axis;
    e1_ = (s_.referenceDirection - s_.referenceDirection.dot(a)*a).normalized();
    e2_ = a.cross(e1_);
}

scalar LigamentCounter::radiusOf(const Vector3& x) const
{
    const Vector3 d = x - s_.centre;
    return (d - d.dot(s_.axis)*s_.axis).norm();
}

scalar LigamentCounter::angleOf(const Vector3& x) const
{
    const Vector3 d = x - s_.centre;
    return std::atan2(d.dot(e2_), d.dot(e1_))/degree;
}

Vector3 LigamentCounter::nearestCopy(const Vector3& x, scalar ref) const
{
    if (!s_.periodic) return x;
    const scalar sectors = std::round(wrap180(angleOf(x) - ref)/s_.sectorAngle);
    if (sectors == 0) return x;
    const Eigen::AngleAxisd back(-sectors*s_.sectorAngle*degree, s_.axis);
    return s_.centre + back*(x - s_.centre);
}

const StructureCount& LigamentCounter::analyse(const ParticleCloud& cloud)
{
    StructureCount& out = result_;
    const scalar l0 = s_.l0;
    const scalar b = s_.linkingLength*l0;

    out.rimRadius = s_.rimRadius;
    if (!(out.rimRadius > 0))
    {
        scalar rMax = -1;
        for (std::size_t i = 0; i < cloud.size(); ++i)
        {
            if (cloud.kind[i] == ParticleKind::solid)
            {
                rMax = std::max(rMax, radiusOf(cloud.positions[i]));
            }
        }
        if (rMax < 0)
        {
            throw Error("ligamentCount: the cloud has no solid particles to take the"
                        " disk's rim radius from; give rimRadius in"
                        " system/ligamentCountDict");
        }
        out.rimRadius = rMax + 0.5*l0;
    }
    const scalar R = out.rimRadius;
    if (s_.periodic && !(R*s_.sectorAngle*degree > 2*b))
    {
        throw Error("ligamentCount: the sector is narrower at the rim than two linking"
                    " lengths: structures would link to their own copies");
    }
    out.cutRadius = R + s_.cutDistance*l0;
    const scalar Rcut = out.cutRadius;

    liquid_.clear();
    for (std::size_t i = 0; i < cloud.size(); ++i)
    {
        if (cloud.kind[i] == ParticleKind::fluid) liquid_.push_back(i);
    }
    const std::size_t n = liquid_.size();
    points_.resize(n);
    radius_.resize(n);
    for (std::size_t k = 0; k < n; ++k)
    {
        points_[k] = cloud.positions[liquid_[k]];
        radius_[k] = radiusOf(points_[k]);
    }
    std::vector<RigidTransform> images;
    if (s_.periodic) images.push_back(s_.sectorRotation);

    out.liquidParticles = n;
    out.structure.assign(cloud.size(), -1);
    out.structureType.assign(cloud.size(), -1);
    out.ligaments.clear();
    out.drops.clear();
    out.filmParticles = out.strayParticles = out.strayStructures = 0;

    // Pass 1: the liquid's structures, attached or not.
    const auto start = std::chrono::steady_clock::now();
    const std::size_t nStructures = finder_.find(points_, b, images);
    structureOf_ = finder_.clusters();
    std::vector<std::size_t> size(nStructures, 0);
    std::vector<char> attached(nStructures, 0);
    for (std::size_t k = 0; k < n; ++k)
    {
        const label c = structureOf_[k];
        ++size[c];
        if (radius_[k] <= R) attached[c] = 1;
    }

    // Pass 2: the attached particles beyond the cut, clustered apart.
    outer_.clear();
    for (std::size_t k = 0; k < n; ++k)
    {
        if (attached[structureOf_[k]] && radius_[k] > Rcut) outer_.push_back(k);
    }
    outerPoints_.resize(outer_.size());
    for (std::size_t o = 0; o < outer_.size(); ++o) outerPoints_[o] = points_[outer_[o]];
    const std::size_t nOuter = finder_.find(outerPoints_, b, images);
    clusteringSeconds_ = std::chrono::duration<double>(
        std::chrono::steady_clock::now() - start).count();
    const std::vector<label>& outerCluster = finder_.clusters();

    // Ligaments: the outer clusters whose tip reaches beyond Rcut + minLength.
    std::vector<scalar> tip(nOuter, 0);
    std::vector<std::size_t> outerSize(nOuter, 0);
    for (std::size_t o = 0; o < outer_.size(); ++o)
    {
        const label c = outerCluster[o];
        tip[c] = std::max(tip[c], radius_[outer_[o]]);
        ++outerSize[c];
    }
    std::vector<label> ligamentOf(nOuter, -1);
    for (std::size_t c = 0; c < nOuter; ++c)
    {
        if (tip[c] - Rcut > s_.minLength*l0)
        {
            ligamentOf[c] = label(out.ligaments.size());
            Ligament lig;
            lig.particles = outerSize[c];
            lig.protrusion = tip[c] - R;
            out.ligaments.push_back(lig);
        }
    }
    // Roots: the mean position of the first layer beyond the cut, each
    // point taken at its copy nearest the ligament's first root point.
    const std::size_t nL = out.ligaments.size();
    std::vector<Vector3> rootSum(nL, Vector3::Zero());
    std::vector<std::size_t> rootCount(nL, 0);
    std::vector<scalar> rootRef(nL, 0);
    for (std::size_t o = 0; o < outer_.size(); ++o)
    {
        const label L = ligamentOf[outerCluster[o]];
        const std::size_t k = outer_[o];
        out.structure[liquid_[k]] = L + 1;
        out.structureType[liquid_[k]] = L >= 0 ? 1 : 0;
        if (L < 0 || radius_[k] > Rcut + b) continue;
        if (rootCount[L] == 0) rootRef[L] = angleOf(points_[k]);
        rootSum[L] += nearestCopy(points_[k], rootRef[L]);
        ++rootCount[L];
    }
    for (std::size_t L = 0; L < nL; ++L)
    {
        // Every outer cluster links to a particle inside Rcut, so it has a
        // point within b of the cut.
        out.ligaments[L].rootAngle = wrap360(angleOf(rootSum[L]/scalar(rootCount[L])));
    }

    // Drops and strays: the detached structures.
    std::vector<label> dropOf(nStructures, -1);
    for (std::size_t c = 0; c < nStructures; ++c)
    {
        if (attached[c]) continue;
        if (size[c] >= std::size_t(s_.minDropParticles))
        {
            dropOf[c] = label(out.drops.size());
            Drop d;
            d.particles = size[c];
            d.diameter = std::cbrt(6*scalar(size[c])/pi)*l0;
            out.drops.push_back(d);
        }
        else
        {
            ++out.strayStructures;
        }
    }
    const std::size_t nD = out.drops.size();
    std::vector<scalar> dropRef(nD, 0);
    std::vector<std::size_t> dropSeen(nD, 0);
    for (std::size_t k = 0; k < n; ++k)
    {
        const label c = structureOf_[k];
        const std::size_t i = liquid_[k];
        if (attached[c])
        {
            if (out.structureType[i] < 0)
            {
                out.structure[i] = 0;
                out.structureType[i] = 0;
            }
            if (out.structureType[i] == 0) ++out.filmParticles;
            continue;
        }
        const label D = dropOf[c];
        if (D < 0)
        {
            out.structureType[i] = 3;
            ++out.strayParticles;
            continue;
        }
        out.structure[i] = label(nL) + D + 1;
        out.structureType[i] = 2;
        if (dropSeen[D]++ == 0) dropRef[D] = angleOf(points_[k]);
        out.drops[D].centroid += nearestCopy(points_[k], dropRef[D]);
    }
    scalar sumD = 0, sumD2 = 0, sumD3 = 0;
    for (Drop& d : out.drops)
    {
        d.centroid /= scalar(d.particles);
        d.radius = radiusOf(d.centroid);
        d.angle = wrap360(angleOf(d.centroid));
        sumD += d.diameter;
        sumD2 += d.diameter*d.diameter;
        sumD3 += d.diameter*d.diameter*d.diameter;
    }
    const scalar nan = std::numeric_limits<scalar>::quiet_NaN();
    out.meanDiameter = nD > 0 ? sumD/scalar(nD) : nan;
    out.sauterDiameter = nD > 0 ? sumD3/sumD2 : nan;
    out.histogram = dropSizeHistogram(out.drops, s_.histogramBins,
                                      s_.histogramMaxDiameter*l0);

    std::vector<scalar> rootAngles(nL);
    for (std::size_t L = 0; L < nL; ++L) rootAngles[L] = out.ligaments[L].rootAngle;
    out.ligamentsInWindow =
        countInWindow(rootAngles, s_.sectorAngle, s_.windowStart, s_.windowAngle);
    return out;
}

} // namespace sph
