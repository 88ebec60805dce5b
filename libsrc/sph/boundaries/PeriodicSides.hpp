/*---------------------------------------------------------------------------*\
Description
    The periodic sides of constant/sphProperties' `periodic` dictionary as
    a boundary model (BoundaryModel.hpp): its pairs (PeriodicTransform.hpp,
    each chosen by its transformType) and the ghost copies across them
    (PeriodicHalo.hpp), which the solver refreshes from their sources.
\*---------------------------------------------------------------------------*/
#pragma once

#include "sph/boundaries/BoundaryModel.hpp"
#include "sph/boundaries/PeriodicHalo.hpp"

namespace sph
{

class PeriodicSides final : public BoundaryModel
{
public:
    explicit PeriodicSides(const BoundaryContext& context);

    PeriodicHalo* ghosts() override { return &halo_; }

    void report(std::ostream& os) const override;

private:
    PeriodicHalo halo_;
};

} // namespace sph
