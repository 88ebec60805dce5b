// sessileDrop: the shape of a drop on a flat wall (post/droplet/SessileDrop.hpp):
// its height above the wall, the radius of the wetted area, their ratio,
// the contact angle of the spherical cap they span, 2 atan(height/radius),
// and the share of the liquid in the first layer on the wall (1: a film one
// particle thick), against Young-Dupre's angle from the lattice sums of the
// attraction (SurfaceTension_Kanaya.hpp, "Wetting") of the surface tension
// settings sphFoam reads (constant/transportProperties, system/sphSchemes).
// Writes, with t0 the first time it runs at,
//     postProcessing/<name>/<t0>/sessileDrop.dat
//         Time height radius heightToRadius contactAngle firstLayer
// lengths in m, the angle in degrees, Young-Dupre in the header.
//
//     wallPoint       (0 0 0);    // a point of the wall's surface [m]
//     wallNormal      (0 0 1);    // into the liquid

#include "functionObjects/FunctionObject.hpp"
#include "post/droplet/SessileDrop.hpp"
#include "post/io/PostProcessingFile.hpp"
#include "sph/case/CaseConstants.hpp"
#include "sph/forces/SurfaceTensionSettings.hpp"
#include "sph/kernels/Kernel.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;

namespace sph
{
namespace functionObjects
{

namespace
{

double degrees(double radians) { return 180/pi*radians; }

std::string angleText(double radians) { return formatFixed(degrees(radians), 1) + " degrees"; }

} // namespace

class SessileDrop final : public FunctionObject
{
public:
    static constexpr const char* typeName = "sessileDrop";

    SessileDrop(const std::string& name, const Dictionary& dict, const Context& context)
    :
        FunctionObject(name, context),
        l0_(readCaseConstants(caseDir()).l0),
        wallPoint_(dict.get<Vector3>("wallPoint")),
        wallNormal_(readWallNormal(dict)),
        wetting_(readWetting()),
        dat_(caseDir(), name, context.startTime, "sessileDrop.dat",
             {"Time", "height", "radius", "heightToRadius", "contactAngle", "firstLayer"},
             8, PostProcessingFile::Writing::rowByRow)
    {
        dat_.comment(wetting_);
        dat_.comment("height, radius [m] (each includes l0/2); contactAngle 2 atan(height/radius)"
                     " [degrees], 180 without contact; firstLayer: share of the liquid within l0"
                     " of the wall");
        std::cout << wetting_ << "\n";
    }

    void execute(const ParticleCloud& cloud, const TimeInstant& t, bool) override
    {
        const sph::SessileDrop d = sessileDrop(cloud, l0_, wallPoint_, wallNormal_);
        dat_.row({t.value, d.height, d.radius, d.radius > 0 ? d.height/d.radius : 0.0,
                  degrees(d.contactAngle()), d.firstLayer});
        std::cout << name() << ": " << d.particles << " fluid particles, height "
                  << formatFixed(d.height/l0_, 2) << " l0, wetted radius "
                  << formatFixed(d.radius/l0_, 2) << " l0, "
                  << (d.radius > 0 ? "contact angle " + angleText(d.contactAngle())
                                   : std::string("no contact with the wall"))
                  << ", " << formatFixed(100*d.firstLayer, 1)
                  << " % of the liquid in the first layer\n";
    }

    void end() override
    {
        dat_.close();
        std::cout << "\nwriting " << fs::relative(dat_.path(), caseDir()).string() << "\n";
    }

private:
    scalar l0_;
    Vector3 wallPoint_;
    Vector3 wallNormal_;
    std::string wetting_;           // the header's Young-Dupre line, read before dat_ opens
    PostProcessingFile dat_;

    static Vector3 readWallNormal(const Dictionary& dict)
    {
        const Vector3 n = dict.get<Vector3>("wallNormal");
        if (!(n.norm() > 0))
        {
            dict.fail("wallNormal", "the wall normal must not be zero");
        }
        return n;
    }

    std::string readWetting() const
    {
        const Dictionary transport =
            Dictionary::fromFile(caseDir()/"constant"/"transportProperties");
        const Dictionary schemes = Dictionary::fromFile(caseDir()/"system"/"sphSchemes");
        const SurfaceTensionSettings s =
            SurfaceTensionSettings::read(transport, schemes, selectKernel(schemes, l0_), l0_);
        if (!s.enabled())
        {
            transport.fail("sigma", "a drop on a wall needs the surface tension sigma > 0");
        }
        const double cosine = s.youngDupreCosine();
        const std::string young = cosine >= 1
            ? "complete wetting (Young-Dupre cos theta = " + formatFixed(cosine, 3) + ")"
            : "Young-Dupre contact angle " + angleText(std::acos(std::max(cosine, -1.0)))
              + " (cos theta = " + formatFixed(cosine, 3) + ")";
        std::ostringstream head;
        head << "wettingFactor " << s.wetting << ", surfaceTensionModel " << s.model
             << ", c = " << s.coefficient << ": " << young;
        return head.str();
    }
};

const FunctionObject::Selection::Add<SessileDrop> addSessileDrop;

} // namespace functionObjects
} // namespace sph
