/*---------------------------------------------------------------------------*\
Description
    The part of CloudVtp that uses VTK, built as a module of its own
    (libsphVtpWriter.so) that writeCloudVtp loads on its first file, so
    that an application that writes no VTK file does not load VTK. The
    fields are chosen and the copies' motions computed by the caller.
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/fields/ParticleCloud.hpp"
#include "vtkIO/SectorRotation.hpp"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace sph
{

using WriteVtp = std::size_t (*)(const ParticleCloud& cloud, const std::filesystem::path& file,
                                 const std::vector<std::string>& fields,
                                 const std::vector<SectorRotation::Copy>& motions,
                                 bool markCopies, bool ascii);

} // namespace sph

//- The module's entry: points, vertices, the fields, and with markCopies
//  the arrays periodicCopy and copyIndex; returns the points written.
extern "C" std::size_t sphWriteVtp(const sph::ParticleCloud& cloud,
                                   const std::filesystem::path& file,
                                   const std::vector<std::string>& fields,
                                   const std::vector<sph::SectorRotation::Copy>& motions,
                                   bool markCopies, bool ascii);
