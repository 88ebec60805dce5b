/*---------------------------------------------------------------------------*\
Description
    One particle cloud as a VTK XML PolyData file (.vtp), written by VTK's
    own vtkXMLPolyDataWriter: inline binary data arrays, ZLib compressed
    and base64 encoded (or plain ascii, for debugging). No appended
    section: with Debian 12's current expat, VTK 9.2's and ParaView 5.11's
    readers reject files that have one.

    The file holds the positions as float64 points, one vertex cell per
    point (so ParaView draws the points without a Glyph filter), and each
    particle field as point data:
        scalar field    float64, 1 component
        vector field    float64, 3 components
        label field     int32
        kind            int32 "kind" (0 fluid, 1 solid, 2 inflow)

    With periodic copies the computed particles come first, then copy 1,
    2, ... of all of them, each rotated as a whole: positions about the
    axis through the centre, every vector field about the axis. Two more
    arrays tell them apart:
        periodicCopy    uint8, 0 computed particle, 1 copy
        copyIndex       int32, k of copy k (0 for the computed particles)
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/fields/ParticleCloud.hpp"
#include "vtkIO/SectorRotation.hpp"
#include "vtkIO/VtpWriter.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sph
{

struct PeriodicCopies
{
    SectorRotation rotation;
    int copies = 0;     // besides the computed particles
};

struct VtpWriteOptions
{
    //- Fields to write as point data; empty means every field. positions
    //  are always the points and need not be listed.
    std::vector<std::string> fields;
    bool ascii = false;
    std::optional<PeriodicCopies> periodic;
};

//- Loads VTK's writer module (libsphVtpWriter.so) if not yet loaded, as the
//  first file does: an exporter calls it at its start, so that a missing
//  module stops a solve before its first step, not at its first export.
//  Throws sph::Error naming the folders searched.
WriteVtp loadVtpWriter();

//- Write the cloud to file; returns the number of points written
//  (particles times one plus the number of copies). Throws sph::Error if a
//  requested field does not exist (listing those that do) or if VTK cannot
//  write the file.
std::size_t writeCloudVtp(const ParticleCloud& cloud,
                          const std::filesystem::path& file,
                          const VtpWriteOptions& opts);

} // namespace sph
