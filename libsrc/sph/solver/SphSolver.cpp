#include "sph/solver/SphSolver.hpp"

#include "sph/solver/listScans.hpp"

#include "core/error/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace sph
{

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
    constants_(CaseConstants::read(sphProperties, transportProperties, &g)),
    kernel_(selectKernel(sphSchemes, constants_.l0)),
    support_(kernelSupport(kernel_)),
    tension_
    (
        SurfaceTensionSettings::read(transportProperties, sphSchemes, kernel_, constants_.l0)
    ),
    limits_(sphSolution, constants_, kernel_, cloud.positions),
    corrector_(sphSolution, kernel_, constants_.l0, constants_.rho0),
    forces_(constants_.g, constants_.nu, corrector_.mass()/constants_.rho0, kernel_, constants_.l0,
            sphSchemes.findDict("viscosity")),
    fluidLists_(NeighbourList::readSkin(sphSchemes)),
    solidLists_(fluidLists_.skinFraction()),
    boundaries_
    ({
        sphProperties, cloud.positions, constants_.l0, constants_.rho0,
        support_*(1 + fluidLists_.skinFraction()),
        constants_.sector ? &*constants_.sector : nullptr
    }),
    halo_(boundaries_.ghosts())
{
    if (cloud.size() >= std::size_t(std::numeric_limits<std::uint32_t>::max()/2))
    {
        throw Error("too many particles for 32-bit particle indices");
    }

    forces_.setSurfaceTension(tension_, constants_.rho0, constants_.l0, kernel_);
    // The particles a boundary moves have its motion's velocities from the start.
    boundaries_.start(cloud_);
}


ListedParticles SphSolver::listed() const
{
    return {fluidLists_, fluidTargets_.data(), nFluid_, x_.data(), cloud_.size(),
            ghostSources(), cloud_.kind.data(), cloud_.origId.data()};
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
    if (boundaries_.move(k, x, u, idx, n, dt)) return;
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
    separateCoincident(listed(), constants_.l0, x_.data(), cloud_.positions.data(), coincident_);

    if (forces_.needsAttractionWeights())
    {
        attraction_.resize(nAll);
        forces_.attractionWeights(cloud_.kind.data(), n, attraction_.data());
        updateGhostScalars(attraction_.data());
        forces_.setAttractionWeights(attraction_.data());
    }

    findVisibleSolids(listed(), fluidTargets_.size(), solids_, seen_, visibleSolids_);
    for (const std::uint32_t s : solids_)
    {
        if (!seen_[s]) rho_[s] = constants_.rho0;     // never summed: reported as at rest
    }
    solidLists_.buildOnGridOf(fluidLists_, x_.data(), visibleSolids_.data(), visibleSolids_.size());

    if (!built_) warnThinWalls(listed(), constants_.l0, support_);
    built_ = true;
    particlesChanged_ = false;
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

    const bool compressionOnly = corrector_.compressionOnly();
    corrector_.pressureTerm(fluidLists_, 0, nTargets, compressionOnly, rho_.data(), P_.data());
    // Walls push, never pull (see DensityCorrector.hpp).
    corrector_.pressureTerm(solidLists_, 0, visibleSolids_.size(), true, rho_.data(), P_.data());
    updateGhostScalars(P_.data());

    // The error the corrector acts on.
    std::tie(stats_.maxDensityError, stats_.meanDensityError) = corrector_.densityErrors(rho_.data(), fluidTargets_.data(), nFluid_);
}


void SphSolver::step(scalar dt)
{
    const std::size_t n = cloud_.size();
    {
        Profiler::Scope timer(profiler_, Phase::neighbourSearch);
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
        Profiler::Scope timer(profiler_, Phase::forces);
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
            Profiler::Scope timer(profiler_, Phase::density);
            updateGhosts(x_, true);
            densityAndPressure();
        }
        if (tolerance > 0 && stats_.maxDensityError < tolerance)
        {
            break;
        }

        Profiler::Scope timer(profiler_, Phase::corrections);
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
        Profiler::Scope timer(profiler_, Phase::density);
        updateGhosts(x_, true);
        corrector_.density(kernel_, fluidLists_, 0, nFluid, x, rhoFinal_.data());
        std::tie(stats_.finalMaxDensityError, stats_.finalMeanDensityError) =
            corrector_.densityErrors(rhoFinal_.data(), fluidTargets_.data(), nFluid_);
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
    const ParticleChanges changes = boundaries_.changeParticles(cloud_, t);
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
    forces_.setGravityScale(gravityRamp(t, constants_.gravityRampTime));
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
    return limits_.wanted(maxCo, vMax);
}


void SphSolver::prepareWrite()
{
    // rebuild() wraps and sorts the cloud itself; the working arrays
    // follow at the next step.
    Profiler::Scope timer(profiler_, Phase::neighbourSearch);
    rebuild();
}

} // namespace sph
