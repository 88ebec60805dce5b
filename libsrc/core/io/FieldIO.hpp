/*---------------------------------------------------------------------------*\
Description
    Reading and writing particle clouds where OpenFOAM keeps them:
    <case>/<time>/lagrangian/<cloud>/<field>, one file per field with a
    FoamFile header, ascii or binary, in the layout of OpenFOAM's
    lagrangian fields; `positions` is the Cloud<passiveParticle> form
    `(x y z) celli` with celli 0 (the one-cell mesh of BoxMesh.hpp), which
    ParaView's OpenFOAM reader reads. Reading checks counts, brackets and
    sizes, and reports a truncated or corrupt file as an IOError naming
    the file (and the line in ascii).

    See docs/userGuide.md, "3. A case", for the file layout.
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/fields/ParticleCloud.hpp"
#include "core/io/WriteOptions.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace sph
{

//- Write every field of the cloud into dir (the cloud's folder, created
//  if missing). location is the header's location entry, e.g.
//  "0.001/lagrangian/particles".
void writeCloudFields(const ParticleCloud& cloud,
                      const std::filesystem::path& dir,
                      const std::string& location,
                      const WriteOptions& opts);

//- Write one label field file dir/name into an existing cloud folder (a
//  post-processing result added to a time folder): written under a hidden
//  name and renamed when complete, so a reader never sees half a file.
void writeLabelField(const std::vector<label>& values,
                     const std::filesystem::path& dir,
                     const std::string& name,
                     const std::string& location,
                     const WriteOptions& opts);

//- Read all field files found in dir into a cloud named dir.filename().
//  Core fields that are missing are an error except origId (then
//  0..N-1) and kind (then fluid). Unknown files become extra fields by
//  their class. Files with other classes are skipped.
ParticleCloud readCloudFields(const std::filesystem::path& dir);

//- <case>/<timeName>/lagrangian/<cloudName>
std::filesystem::path cloudPath(const std::filesystem::path& caseDir,
                                const std::string& timeName,
                                const std::string& cloudName = "particles");

//- Write the header block (FoamFile { ... }) used by every file we write.
//  format: "ascii" or "binary".
std::string foamHeader(const std::string& className,
                       const std::string& location,
                       const std::string& object,
                       const std::string& format = "ascii");

//- Banner comment that opens every file we write (OpenFOAM style).
std::string fileBanner();

} // namespace sph
