/*---------------------------------------------------------------------------*\
Description
    Inflow buffers: boundary models (BoundaryModel.hpp) that move the
    particles of kind inflow on a prescribed path and turn them into fluid
    where the buffer ends, creating new ones behind, chosen by the `type`
    word of constant/sphProperties' `inflow` dictionary (one .cpp each):

        annularSector   a band of an annular sector on a rotating disk
                        (AnnularSectorInflow.hpp; the default)

    Without the dictionary inflow particles keep their own velocity and
    nothing is created.
\*---------------------------------------------------------------------------*/
#pragma once

#include "sph/boundaries/BoundaryModel.hpp"

namespace sph
{

class Inflow : public BoundaryModel
{
public:
    using Selection = RunTimeSelection<Inflow, const Dictionary&, const BoundaryContext&>;

    //- The inflow of sphProperties' `inflow` dictionary dict.
    static std::unique_ptr<Inflow> New(const Dictionary& dict, const BoundaryContext& context)
    {
        return Selection::New(dict, {"type", "inflow", "annularSector"}, dict, context);
    }

    std::optional<ParticleKind> moves() const override { return ParticleKind::inflow; }

    bool changesParticles() const override { return true; }
};

} // namespace sph
