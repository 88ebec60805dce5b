#include "vtkIO/CloudVtp.hpp"

#include "core/error/error.hpp"
#include "vtkIO/VtpWriter.hpp"

#include <dlfcn.h>

#include <algorithm>

namespace sph
{

namespace
{

//- Fields to write, in the cloud's visiting order; checks the request.
std::vector<std::string> selectFields(const ParticleCloud& cloud,
                                      const std::vector<std::string>& requested)
{
    const std::vector<std::string> available = cloud.fieldNames();
    for (const std::string& name : requested)
    {
        if (std::find(available.begin(), available.end(), name) == available.end())
        {
            std::string list;
            for (const std::string& a : available) list += " " + a;
            throw Error("cloud '" + cloud.name() + "' has no field '" + name
                      + "'; its fields are:" + list);
        }
    }

    std::vector<std::string> selected;
    for (const std::string& name : available)
    {
        if (name == "positions") continue;
        if (requested.empty()
         || std::find(requested.begin(), requested.end(), name) != requested.end())
        {
            selected.push_back(name);
        }
    }
    return selected;
}

//- The copies' motions, copy 0 being the identity.
std::vector<SectorRotation::Copy> copyMotions(const VtpWriteOptions& opts)
{
    std::vector<SectorRotation::Copy> motions;
    const int copies = opts.periodic ? opts.periodic->copies : 0;
    for (int k = 0; k <= copies; ++k)
    {
        motions.push_back(opts.periodic
            ? opts.periodic->rotation.copy(k)
            : SectorRotation::Copy{Eigen::Matrix3d::Identity(), Vector3::Zero()});
    }
    return motions;
}

// VTK is loaded with the writer, on the first file: an application that
// writes none (a solve without vtkExport) does not map VTK's libraries
// (about 20 MB resident). The writer lies in lib/ beside bin/, or two
// levels up for the test binaries of a build tree.
WriteVtp loadWriter()
{
    const std::filesystem::path exeDir =
        std::filesystem::read_symlink("/proc/self/exe").parent_path();
    for (const std::filesystem::path& dir : {exeDir/".."/"lib", exeDir/".."/".."/"lib"})
    {
        const std::filesystem::path lib = dir/"libsphVtpWriter.so";
        if (!std::filesystem::exists(lib)) continue;
        void* handle = dlopen(lib.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle)
        {
            throw Error("cannot load the VTK writer " + lib.string() + ": " + dlerror());
        }
        if (void* f = dlsym(handle, "sphWriteVtp")) return reinterpret_cast<WriteVtp>(f);
        throw Error(lib.string() + " has no sphWriteVtp");
    }
    throw Error("the VTK writer libsphVtpWriter.so is not in " + (exeDir/".."/"lib").string()
                + " (build or install it with the applications)");
}

} // namespace

WriteVtp loadVtpWriter()
{
    static const WriteVtp write = loadWriter();
    return write;
}

std::size_t writeCloudVtp(const ParticleCloud& cloud,
                          const std::filesystem::path& file,
                          const VtpWriteOptions& opts)
{
    const WriteVtp write = loadVtpWriter();
    return write(cloud, file, selectFields(cloud, opts.fields), copyMotions(opts),
                 opts.periodic.has_value(), opts.ascii);
}

} // namespace sph
