/*---------------------------------------------------------------------------*\
Description
    How the density corrector treats a free surface, chosen by
    sphSolution's `freeSurface` word (one .cpp each):

        compressionOnly     corrects compression only, so that the deficit
                            of surface particles does not pull them inwards
                            (the default; CompressionOnlyFreeSurface.cpp)
        full                the signed error, for confined flows
                            (FullErrorFreeSurface.cpp)

    See docs/method.md, "3. The velocity correction".
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/selection/RunTimeSelection.hpp"

#include <memory>

namespace sph
{

class FreeSurfaceTreatment
{
public:
    //- Constructors take sphSolution, for entries of their own.
    using Selection = RunTimeSelection<FreeSurfaceTreatment, const Dictionary&>;

    static std::unique_ptr<FreeSurfaceTreatment> New(const Dictionary& sphSolution)
    {
        return Selection::New(sphSolution, {"freeSurface", "free surface", "compressionOnly"},
                              sphSolution);
    }

    virtual ~FreeSurfaceTreatment() = default;

    //- Its sphSolution word.
    virtual const char* name() const = 0;

    //- Whether the fluid's density error is clipped to compression,
    //  e = max(rho - rho0, 0).
    virtual bool compressionOnly() const = 0;
};

} // namespace sph
