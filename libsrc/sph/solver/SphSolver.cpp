#include "sph/solver/SphSolver.hpp"

#include "core/error/error.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <optional>
#include <tuple>

namespace sph
{

namespace
{

//- A profiler scope when there is a profiler.
class PhaseTimer
{
public:
    PhaseTimer(Profiler* profiler, Phase phase)
    {
        if (profiler) scope_.emplace(*profiler, phase);
    }

private:
    std::optional<Profiler::Scope> scope_;
};

scalar readSpacing(const Dictionary& sphProperties)
{
    const scalar l0 = sphProperties.get<double>("particleSpacing");
    if (!(l0 > 0))
    {
        sphProperties.fail("particleSpacing", "the particle spacing l0 must be > 0");
    }
    return l0;
}

scalar readRho0(const Dictionary& transportProperties)
{
    const scalar rho0 = transportProperties.get<double>("rho0");
    if (!(rho0 > 0))
    {
        transportProperties.fail("rho0", "the density rho0 must be > 0");
    }
    return rho0;
}

scalar readNu(const Dictionary& transportProperties, scalar rho0)
{
    const bool hasNu = transportProperties.found("nu");
    const bool hasMu = transportProperties.found("mu");
    if (hasNu == hasMu)
    {
        transportProperties.fail
        (
            "nu", "give exactly one of 'nu' (kinematic viscosity) and 'mu' (dynamic viscosity)"
        );
    }
    const std::string key = hasNu ? "nu" : "mu";
    const scalar value = transportProperties.get<double>(key);
    if (!(value >= 0))
    {
        transportProperties.fail(key, "the viscosity must be >= 0");
    }
    return hasNu ? value : value/rho0;
}

scalar readSkin(const Dictionary& sphSchemes)
{
    const Dictionary* search = sphSchemes.findDict("neighbourSearch");
    const scalar skin = search ? search->getOrDefault<double>("skin", 0.1) : 0.1;
    if (!(skin > 0 && skin < 1))
    {
        search->fail("skin", "the skin, a fraction of the support radius, must lie in (0, 1)");
    }
    return skin;
}

//- sqrt(|g| H), H the extent of the particles along g.
scalar gravityVelocityScale(const Vector3& g, const std::vector<Vector3>& x)
{
    const scalar gMag = g.norm();
    if (!(gMag > 0) || x.empty())
    {
        return 0;
    }
    const Vector3 n = g/gMag;
    scalar lo = std::numeric_limits<scalar>::max();
    scalar hi = -lo;
    for (const Vector3& p : x)
    {
        lo = std::min(lo, n.dot(p));
        hi = std::max(hi, n.dot(p));
    }
    return std::sqrt(gMag*(hi - lo));
}

} // namespace


SphSolver::SphSolver
(
    ParticleCloud& cloud,
    const Dictionary& sphSchemes,
    const Dictionary& sphSolution,
    const Dictionary& transportProperties,
    const Dictionary& g,
    const Dictionary& sphProperties,
    Profiler* profiler
)
:
    cloud_(cloud),
    profiler_(profiler),
    l0_(readSpacing(sphProperties)),
    rho0_(readRho0(transportProperties)),
    nu_(readNu(transportProperties, rho0_)),
    kernel_(selectKernel(sphSchemes, l0_)),
    support_(kernelSupport(kernel_)),
    velocityScale_(gravityVelocityScale(g.get<Vector3>("value"), cloud.positions)),
    rampTime_(g.getOrDefault<double>("rampTime", 0)),
    capillaryFactor_(sphSolution.getOrDefault<double>("capillaryTimeStepFactor", 0.1)),
    corrector_(sphSolution, kernel_, l0_, rho0_),
    forces_(g.get<Vector3>("value"), nu_, corrector_.mass()/rho0_, kernel_, l0_,
            sphSchemes.findDict("viscosity")),
    boundaries_
    (
        readBoundaries
        ({
            sphProperties, cloud.positions, l0_, rho0_, support_*(1 + readSkin(sphSchemes))
        })
    ),
    fluidLists_(readSkin(sphSchemes)),
    solidLists_(readSkin(sphSchemes))
{
    if (cloud.size() >= std::size_t(std::numeric_limits<std::uint32_t>::max()/2))
    {
        throw Error("too many particles for 32-bit particle indices");
    }

    if (!(capillaryFactor_ > 0 && capillaryFactor_ <= 1))
    {
        sphSolution.fail("capillaryTimeStepFactor",
                         "expected a factor in (0, 1] of the capillary time-step limit");
    }

    if (!(rampTime_ >= 0))
    {
        g.fail("rampTime", "the gravity ramp time must be >= 0 (0 switches it off)");
    }

    // OpenFOAM's constant/g carries its dimensions; the value is SI anyway.
    g.findEntry("dimensions");

    tension_ = SurfaceTensionSettings::read(transportProperties, sphSchemes, kernel_, l0_);
    forces_.setSurfaceTension(tension_, rho0_, l0_, kernel_);

    for (const std::unique_ptr<BoundaryModel>& b : boundaries_)
    {
        if (PeriodicHalo* ghosts = b->ghosts())
        {
            if (halo_) throw Error("only one boundary model may make periodic copies");
            halo_ = ghosts;
        }
        if (const std::optional<ParticleKind> kind = b->moves())
        {
            const BoundaryModel*& mover = movers_[std::size_t(*kind)];
            if (mover) throw Error("two boundary models move the same kind of particle");
            mover = b.get();
        }
        if (b->changesParticles()) changers_.push_back(b.get());
    }

    // Walls and inflow have the velocities of their motion from the start.
    std::vector<std::uint32_t> idx;
    for (const ParticleKind kind : {ParticleKind::solid, ParticleKind::inflow})
    {
        const BoundaryModel* mover = movers_[std::size_t(kind)];
        if (!mover) continue;
        idx.clear();
        for (std::size_t i = 0; i < cloud_.size(); ++i)
        {
            if (cloud_.kind[i] == kind) idx.push_back(std::uint32_t(i));
        }
        mover->start(cloud_.positions.data(), cloud_.U.data(), idx.data(), idx.size());
    }
}


const std::uint32_t* SphSolver::ghostSources() const
{
    return halo_ ? halo_->sources().data() : nullptr;
}


template<class T>
void SphSolver::updateGhostScalars(T* s) const
{
    if (halo_) halo_->refreshScalars(s, cloud_.size());
}


void SphSolver::movePrescribed
(
    ParticleKind k,
    const std::uint32_t* idx,
    std::size_t n,
    scalar dt
)
{
    Vector3* x = x_.data();
    Vector3* u = u_.data();
    if (const BoundaryModel* mover = movers_[std::size_t(k)])
    {
        mover->move(x, u, idx, n, dt);
        return;
    }
    #pragma omp parallel for schedule(static)
    for (std::size_t t = 0; t < n; ++t)
    {
        x[idx[t]] += u[idx[t]]*dt;
    }
}


void SphSolver::updateGhosts(std::vector<Vector3>& f, bool asPoints)
{
    if (halo_)
    {
        halo_->refreshVectors(f.data(), cloud_.size(), asPoints);
    }
}


void SphSolver::rebuild()
{
    const std::size_t n = cloud_.size();

    if (halo_)
    {
        halo_->wrap(cloud_.positions.data(), cloud_.U.data(), n);
    }

    fluidLists_.sortOrder(cloud_.positions, fluidLists_.cellSize(support_), order_);
    cloud_.permute(order_);

    fluidTargets_.clear();
    solids_.clear();
    for (std::size_t i = 0; i < n; ++i)
    {
        if (cloud_.kind[i] == ParticleKind::fluid) fluidTargets_.push_back(std::uint32_t(i));
        else if (cloud_.kind[i] == ParticleKind::solid) solids_.push_back(std::uint32_t(i));
    }
    nFluid_ = fluidTargets_.size();
    for (std::size_t i = 0; i < n; ++i)
    {
        if (cloud_.kind[i] == ParticleKind::inflow) fluidTargets_.push_back(std::uint32_t(i));
    }

    if (halo_) halo_->build(cloud_.positions.data(), n);
    const std::size_t nAll = n + nGhosts();
    x_.resize(nAll);
    u_.resize(nAll);
    rho_.resize(nAll);
    P_.resize(nAll);
    rhoFinal_.resize(n);
    dr_.resize(n);
    acc_.resize(n);
    std::copy(cloud_.positions.begin(), cloud_.positions.end(), x_.begin());
    std::copy(cloud_.U.begin(), cloud_.U.end(), u_.begin());
    updateGhosts(x_, true);

    fluidLists_.build(x_.data(), nAll, fluidTargets_.data(), fluidTargets_.size(), support_);
    separateCoincident();

    if (forces_.needsAttractionWeights())
    {
        attraction_.resize(nAll);
        const scalar w = forces_.wettingFactor();
        for (std::size_t i = 0; i < n; ++i)
        {
            attraction_[i] = cloud_.kind[i] == ParticleKind::solid
                ? SurfaceTension_KanayaWetting::solidWeight(w) : scalar(1);
        }
        updateGhostScalars(attraction_.data());
        forces_.setAttractionWeights(attraction_.data());
    }

    // The solid particles some fluid or inflow particle can see (through a
    // ghost: its source).
    seen_.assign(n, 0);
    const std::uint32_t* sources = ghostSources();
    const std::size_t nTargets = fluidTargets_.size();
    #pragma omp parallel for schedule(static)
    for (std::size_t t = 0; t < nTargets; ++t)
    {
        for (const std::uint32_t* b = fluidLists_.begin(t); b != fluidLists_.end(t); ++b)
        {
            const std::uint32_t j = *b < n ? *b : sources[*b - n];
            if (cloud_.kind[j] == ParticleKind::solid)
            {
                #pragma omp atomic write
                seen_[j] = 1;
            }
        }
    }
    visibleSolids_.clear();
    for (const std::uint32_t s : solids_)
    {
        if (seen_[s]) visibleSolids_.push_back(s);
        else rho_[s] = rho0_;        // never summed: reported as at rest
    }
    solidLists_.buildOnGridOf(fluidLists_, x_.data(), visibleSolids_.data(), visibleSolids_.size());

    if (!built_) checkWallThickness();
    built_ = true;
    particlesChanged_ = false;
}


void SphSolver::checkWallThickness() const
{
    // A fluid particle at a wall needs wall particles as deep into the wall
    // as its support reaches, or the wall's back side leaves a density
    // deficit that lets the fluid in. Along the wall normal seen from a
    // (the mean direction to its solid neighbours within the support), the
    // deepest listed solid neighbour of a full wall lies less than one
    // spacing short of the support radius; deeper than that the next layer
    // is outside anyway. The depth looks into the skin too: at h = l0 the
    // second layer lies exactly on the support radius.
    const std::size_t n = cloud_.size();
    const std::uint32_t* sources = ghostSources();
    const scalar support2 = support_*support_;
    std::size_t thin = 0;
    scalar worstDepth = support_;
    std::size_t worst = 0;
    for (std::size_t t = 0; t < nFluid_; ++t)
    {
        const std::uint32_t a = fluidTargets_[t];
        Vector3 normal = Vector3::Zero();
        int nSolid = 0;
        for (const std::uint32_t* b = fluidLists_.begin(t); b != fluidLists_.end(t); ++b)
        {
            const std::uint32_t j = *b < n ? *b : sources[*b - n];
            const Vector3 d = x_[*b] - x_[a];
            if (cloud_.kind[j] == ParticleKind::solid && d.squaredNorm() < support2)
            {
                normal += d;
                ++nSolid;
            }
        }
        if (nSolid < 3 || !(normal.squaredNorm() > 0)) continue;
        normal.normalize();
        scalar depth = 0;
        for (const std::uint32_t* b = fluidLists_.begin(t); b != fluidLists_.end(t); ++b)
        {
            const std::uint32_t j = *b < n ? *b : sources[*b - n];
            if (cloud_.kind[j] == ParticleKind::solid)
            {
                depth = std::max(depth, (x_[*b] - x_[a]).dot(normal));
            }
        }
        if (depth + 0.95*l0_ < support_)
        {
            ++thin;
            if (depth < worstDepth) { worstDepth = depth; worst = a; }
        }
    }
    if (thin)
    {
        const Vector3& x = x_[worst];
        std::cerr << "Warning: " << thin << " fluid particle(s) see a wall thinner than the"
                     " kernel support; e.g. origId " << cloud_.origId[worst] << " at ("
                  << x.x() << " " << x.y() << " " << x.z() << "): wall particles only "
                  << worstDepth/l0_ << " l0 deep along the wall normal, support "
                  << support_/l0_ << " l0. Add wall layers (the support is 2 hRatio l0)"
                     " or the fluid may leak through.\n";
    }
}


void SphSolver::separateCoincident()
{
    // Two particles at the same place see no kernel gradient between them
    // (gradW vanishes at r = 0), so no correction can ever part them: they
    // would move as one particle of twice the mass. Of such a pair the one
    // later in the list steps aside by 1e-3 l0, in a direction fixed by its
    // origId (reproducible at any thread count); the corrections then push
    // the pair apart. Only fluid moves; the test per pair is one compare.
    const scalar tiny2 = (1e-6*l0_)*(1e-6*l0_);
    const std::size_t n = cloud_.size();
    coincident_.assign(nFluid_, 0);
    std::size_t moved = 0;
    #pragma omp parallel for schedule(static) reduction(+:moved)
    for (std::size_t t = 0; t < nFluid_; ++t)
    {
        const std::uint32_t a = fluidTargets_[t];
        for (const std::uint32_t* b = fluidLists_.begin(t); b != fluidLists_.end(t); ++b)
        {
            if (*b < a && *b < n && (x_[a] - x_[*b]).squaredNorm() < tiny2)
            {
                coincident_[t] = 1;
                ++moved;
                break;
            }
        }
    }
    for (std::size_t t = 0; moved && t < nFluid_; ++t)
    {
        if (!coincident_[t]) continue;
        const std::uint32_t a = fluidTargets_[t];
        const scalar phi = 2.399963*scalar(cloud_.origId[a]);     // golden angle
        const Vector3 dir = Vector3(std::cos(phi), std::sin(phi), 0.5).normalized();
        x_[a] += (1e-3*l0_)*dir;
        cloud_.positions[a] = x_[a];
    }
    if (moved)
    {
        std::cerr << "Warning: " << moved << " fluid particle(s) coincided with another;"
                     " moved by 1e-3 l0 so that the corrections can separate them\n";
    }
}


void SphSolver::copyIn()
{
    std::copy(cloud_.positions.begin(), cloud_.positions.end(), x_.begin());
    std::copy(cloud_.U.begin(), cloud_.U.end(), u_.begin());
}


void SphSolver::copyOut()
{
    const std::size_t n = cloud_.size();
    std::copy(x_.begin(), x_.begin() + n, cloud_.positions.begin());
    std::copy(u_.begin(), u_.begin() + n, cloud_.U.begin());
    std::copy(rho_.begin(), rho_.begin() + n, cloud_.rho.begin());
}


void SphSolver::densityAndPressure()
{
    const std::size_t nTargets = fluidTargets_.size();
    corrector_.density(kernel_, fluidLists_, 0, nTargets, x_.data(), rho_.data());
    corrector_.density(kernel_, solidLists_, 0, visibleSolids_.size(), x_.data(), rho_.data());

    const bool compressionOnly =
        corrector_.compressionOnly();
    corrector_.pressureTerm(fluidLists_, 0, nTargets, compressionOnly, rho_.data(), P_.data());
    // Walls push, never pull (see DensityCorrector.hpp).
    corrector_.pressureTerm(solidLists_, 0, visibleSolids_.size(), true, rho_.data(), P_.data());
    updateGhostScalars(P_.data());

    // The error the corrector acts on.
    std::tie(stats_.maxDensityError, stats_.meanDensityError) = densityErrors(rho_.data());
}


std::pair<scalar, scalar> SphSolver::densityErrors(const scalar* rho) const
{
    const bool compressionOnly =
        corrector_.compressionOnly();
    scalar maxE = 0;
    scalar sumE = 0;
    const scalar rho0 = rho0_;
    const std::uint32_t* targets = fluidTargets_.data();
    const std::size_t nFluid = nFluid_;
    #pragma omp parallel for schedule(static) reduction(max:maxE) reduction(+:sumE)
    for (std::size_t t = 0; t < nFluid; ++t)
    {
        const scalar e = rho[targets[t]] - rho0;
        const scalar err = (compressionOnly ? std::max(e, scalar(0)) : std::abs(e))/rho0;
        // A NaN must not hide behind max: it is reported as infinite.
        maxE = std::max(maxE, err == err ? err : std::numeric_limits<scalar>::infinity());
        sumE += err;
    }
    return {maxE, nFluid ? sumE/scalar(nFluid) : 0};
}


void SphSolver::step(scalar dt)
{
    const std::size_t n = cloud_.size();
    {
        PhaseTimer timer(profiler_, Phase::neighbourSearch);
        if (!built_ || particlesChanged_ || x_.size() < n)
        {
            rebuild();
        }
        else
        {
            copyIn();
            updateGhosts(x_, true);
            if (!fluidLists_.valid(x_.data(), n + nGhosts()))
            {
                rebuild();
            }
        }
    }

    Vector3* x = x_.data();
    Vector3* u = u_.data();
    const std::uint32_t* targets = fluidTargets_.data();
    const std::size_t nFluid = nFluid_;
    const std::size_t nTargets = fluidTargets_.size();

    // 1. Explicit forces at (x^n, v^n).
    {
        PhaseTimer timer(profiler_, Phase::forces);
        updateGhosts(u_, false);
        if (forces_.needsSurfaceWeights())
        {
            forces_.surfaceWeights(kernel_, fluidLists_, nTargets, x, attraction_.data());
            updateGhostScalars(attraction_.data());
        }
        forces_.accelerations(kernel_, fluidLists_, nFluid, x, u, acc_.data());
        const Vector3* acc = acc_.data();
        #pragma omp parallel for schedule(static)
        for (std::size_t t = 0; t < nFluid; ++t)
        {
            const std::uint32_t a = targets[t];
            u[a] += acc[a]*dt;
        }
    }

    // 2. Predictor: fluid with its velocity, inflow and walls on their
    // boundaries' paths.
    movePrescribed(ParticleKind::fluid, targets, nFluid, dt);
    movePrescribed(ParticleKind::inflow, targets + nFluid, nTargets - nFluid, dt);
    movePrescribed(ParticleKind::solid, solids_.data(), solids_.size(), dt);

    // 3. Density corrections.
    const scalar invDt = 1/dt;
    const scalar tolerance = corrector_.densityTolerance();
    const scalar dt0 = std::max({lastDt_[0], lastDt_[1], lastDt_[2]});
    const scalar scale = dt0 > dt ? (dt/dt0)*(dt/dt0) : scalar(1);
    lastDt_ = {dt, lastDt_[0], lastDt_[1]};
    stats_.corrections = 0;
    for (int k = 0; k < corrector_.nCorrectors(); ++k)
    {
        {
            PhaseTimer timer(profiler_, Phase::density);
            updateGhosts(x_, true);
            densityAndPressure();
        }
        if (tolerance > 0 && stats_.maxDensityError < tolerance)
        {
            break;
        }

        PhaseTimer timer(profiler_, Phase::corrections);
        corrector_.displacement(kernel_, fluidLists_, 0, nFluid, x, P_.data(), dr_.data(), scale);
        const Vector3* dr = dr_.data();
        #pragma omp parallel for schedule(static)
        for (std::size_t t = 0; t < nFluid; ++t)
        {
            const std::uint32_t a = targets[t];
            x[a] += dr[a];
            u[a] += dr[a]*invDt;
        }
        ++stats_.corrections;
    }
    if (measureFinal_)
    {
        // The fluid's density sums need its neighbours' positions only.
        PhaseTimer timer(profiler_, Phase::density);
        updateGhosts(x_, true);
        corrector_.density(kernel_, fluidLists_, 0, nFluid, x, rhoFinal_.data());
        std::tie(stats_.finalMaxDensityError, stats_.finalMeanDensityError) =
            densityErrors(rhoFinal_.data());
    }
    else
    {
        stats_.finalMaxDensityError = std::numeric_limits<scalar>::quiet_NaN();
        stats_.finalMeanDensityError = stats_.finalMaxDensityError;
    }

    // 4. The corrected state is the new one.
    copyOut();
}


SphSolver::ParticleChanges SphSolver::changeParticles(scalar t)
{
    ParticleChanges changes;
    for (BoundaryModel* b : changers_)
    {
        b->changeParticles(cloud_, t, changes);
    }
    if (changes.converted || changes.removed || changes.created)
    {
        if (cloud_.size() >= std::size_t(std::numeric_limits<std::uint32_t>::max()/2))
        {
            throw Error("too many particles for 32-bit particle indices");
        }
        particlesChanged_ = true;
    }
    return changes;
}


SphSolver::Relaxation SphSolver::relaxInitialState()
{
    Relaxation result;
    const std::size_t n = cloud_.size();
    if (!built_ || particlesChanged_ || x_.size() < n) rebuild();
    const scalar tolerance =
        corrector_.densityTolerance() > 0 ? corrector_.densityTolerance() : scalar(1e-3);
    for (int k = 0; k <= corrector_.initialCorrectors(); ++k)
    {
        updateGhosts(x_, true);
        if (!fluidLists_.valid(x_.data(), n + nGhosts()))
        {
            std::copy(x_.begin(), x_.begin() + n, cloud_.positions.begin());
            rebuild();
            updateGhosts(x_, true);
        }
        densityAndPressure();
        if (k == 0) result.errorBefore = stats_.maxDensityError;
        result.errorAfter = stats_.maxDensityError;
        if (stats_.maxDensityError < tolerance || k == corrector_.initialCorrectors()) break;

        corrector_.displacement(kernel_, fluidLists_, 0, nFluid_, x_.data(), P_.data(), dr_.data());
        const std::uint32_t* targets = fluidTargets_.data();
        Vector3* x = x_.data();
        const Vector3* dr = dr_.data();
        #pragma omp parallel for schedule(static)
        for (std::size_t t = 0; t < nFluid_; ++t)
        {
            x[targets[t]] += dr[targets[t]];
        }
        ++result.corrections;
    }
    std::copy(x_.begin(), x_.begin() + n, cloud_.positions.begin());
    std::copy(rho_.begin(), rho_.begin() + n, cloud_.rho.begin());
    return result;
}


scalar SphSolver::gravityRamp(scalar t, scalar T)
{
    return t < T ? 0.5*(1 - std::cos(pi*t/T)) : scalar(1);
}


void SphSolver::setTime(scalar t)
{
    forces_.setGravityScale(gravityRamp(t, rampTime_));
}


scalar SphSolver::wantedDeltaT(scalar maxCo) const
{
    scalar vMax = 0;
    const std::size_t n = cloud_.size();
    const Vector3* u = cloud_.U.data();
    const ParticleKind* kind = cloud_.kind.data();
    #pragma omp parallel for schedule(static) reduction(max:vMax)
    for (std::size_t i = 0; i < n; ++i)
    {
        if (kind[i] != ParticleKind::solid) vMax = std::max(vMax, u[i].norm());
    }
    const scalar v = std::max(vMax, velocityScale_);
    scalar dt = v > 0 ? maxCo*l0_/v : std::numeric_limits<scalar>::infinity();
    if (nu_ > 0)
    {
        const scalar h = kernelH(kernel_);
        dt = std::min(dt, 0.125*h*h/nu_);
    }
    return std::min(dt, capillaryDeltaT());
}


scalar SphSolver::capillaryDeltaT() const
{
    return tension_.enabled()
         ? capillaryFactor_*std::sqrt(rho0_*l0_*l0_*l0_/(2*pi*tension_.sigma))
         : std::numeric_limits<scalar>::infinity();
}


void SphSolver::prepareWrite()
{
    // rebuild() wraps and sorts the cloud itself; the working arrays
    // follow at the next step.
    PhaseTimer timer(profiler_, Phase::neighbourSearch);
    rebuild();
}

} // namespace sph
