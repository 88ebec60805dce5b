// filmProfile: the liquid film on a spinning disk: thickness and mean
// radial and circumferential velocity in radial bins, against the inviscid
// estimate of the film fed by the inflow and the viscous (Nusselt) film
// (post/film/FilmProfile.hpp). The inflow (r0, u0, h0, rpm, axis) is read
// from constant/sphProperties' `inflow`, the sector from its rotational
// `periodic` side. Writes postProcessing/<name>/<time>/filmProfile.dat.
// check: no time's bin velocity differs from the inviscid one by more than
// maxVelocityError, nor its mean thickness from the inviscid mean by more
// than maxThicknessError.
//
//     radialRange         (0.0312 0.035); // [m] the bins' span
//     binWidth            4;              // [l0]
//     heightRange         (0 0.002);      // [m] above the disk plane
//     maxVelocityError    0.03;           // the check's limits
//     maxThicknessError   0.1;

#include "core/dictionary/readEntries.hpp"
#include "core/error/error.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "post/film/FilmProfile.hpp"
#include "post/io/PostProcessingFile.hpp"
#include "sph/case/CaseConstants.hpp"

#include <cmath>
#include <iostream>
#include <tuple>

namespace fs = std::filesystem;

namespace sph
{
namespace functionObjects
{

class FilmProfile final : public FunctionObject
{
public:
    static constexpr const char* typeName = "filmProfile";

    FilmProfile(const std::string& name, const Dictionary& dict, const Context& context)
    :
        FunctionObject(name, context),
        film_(readFilm(dict)),
        maxVelocityError_(dict.getOrDefault<double>("maxVelocityError", 0.03)),
        maxThicknessError_(dict.getOrDefault<double>("maxThicknessError", 0.1))
    {
        const FilmSettings& f = film_;
        std::cout << "Film on the disk: inflow at r0 = " << f.r0 << " m, u0 = " << f.u0
                  << " m/s, h0 = " << f.h0 << " m, Omega = " << f.omega << " rad/s; sector "
                  << f.sectorAngle*180/pi << " deg; bins of " << f.binWidth << " m in ["
                  << f.rMin << ", " << f.rMax << ")\n";
    }

    void execute(const ParticleCloud& cloud, const TimeInstant& t, bool) override
    {
        const FilmSettings& f = film_;
        const std::vector<FilmBin> bins = filmProfile(cloud, f);

        PostProcessingFile dat(caseDir(), name(), t.name, "filmProfile.dat",
            {"r", "particles", "h", "hInviscid", "hNusselt", "ur", "urInviscid", "ut",
             "utInviscid"});
        dat.comment("film of the fluid particles " + formatFixed(f.zMin*1e3, 3) + " to "
                    + formatFixed(f.zMax*1e3, 3) + " mm above the disk plane; h = N l0^3/"
                    "bin area; inviscid: angular momentum and speed kept from r0");
        std::cout << name() << ":\n     r [mm]  particles   h [um]  inviscid"
                     "  Nusselt   u_r [m/s] inviscid   u_theta inviscid\n";
        for (const FilmBin& b : bins)
        {
            dat.row({b.r, double(b.particles), b.thickness, b.thicknessInviscid,
                     b.thicknessNusselt, b.ur, b.urInviscid, b.ut, b.utInviscid});
            std::cout << "    " << formatFixed(b.r*1e3, 2) << "  " << b.particles
                      << "      " << formatFixed(b.thickness*1e6, 1) << "    "
                      << formatFixed(b.thicknessInviscid*1e6, 1) << "    "
                      << formatFixed(b.thicknessNusselt*1e6, 1) << "      "
                      << formatFixed(b.ur, 3) << "    " << formatFixed(b.urInviscid, 3)
                      << "      " << formatFixed(b.ut, 3) << "  "
                      << formatFixed(b.utInviscid, 3) << "\n";
        }
        dat.close();

        const FilmComparison c = compareFilm(bins);
        const scalar thicknessError =
            c.meanThicknessInviscid > 0
          ? std::abs(c.meanThickness - c.meanThicknessInviscid)/c.meanThicknessInviscid
          : 0;
        std::cout << "mean thickness " << formatFixed(c.meanThickness*1e6, 1)
                  << " um (inviscid " << formatFixed(c.meanThicknessInviscid*1e6, 1)
                  << " um, " << formatFixed(100*thicknessError, 1)
                  << " % off); max velocity error u_r " << formatFixed(100*c.maxUrError, 2)
                  << " %, u_theta " << formatFixed(100*c.maxUtError, 2) << " %\n"
                  << "writing " << fs::relative(dat.path(), caseDir()).string() << "\n";
        if (thicknessError > maxThicknessError_
         || std::max(c.maxUrError, c.maxUtError) > maxVelocityError_
         || !(c.meanThickness > 0))
        {
            failed_ = true;
        }
    }

    void check() const override
    {
        if (failed_)
        {
            throw Error("the film differs from the inviscid estimate by more than"
                        " maxVelocityError " + formatFixed(100*maxVelocityError_, 1)
                      + " % or maxThicknessError " + formatFixed(100*maxThicknessError_, 1)
                      + " % at some time");
        }
    }

private:
    FilmSettings film_;
    scalar maxVelocityError_;
    scalar maxThicknessError_;
    bool failed_ = false;

    FilmSettings readFilm(const Dictionary& dict) const
    {
        const CaseConstants constants = readCaseConstants(caseDir());
        const Dictionary sphProperties =
            Dictionary::fromFile(caseDir()/"constant"/"sphProperties");
        FilmSettings f;
        f.l0 = constants.l0;
        f.nu = constants.nu;
        if (!constants.sector)
        {
            sphProperties.fail("periodic",
                               "filmProfile needs a rotational periodic side (the sector)");
        }
        f.sectorAngle = constants.sector->angle;

        const Dictionary& inflow = sphProperties.subDict("inflow");
        f.centre = inflow.getOrDefault<Vector3>("centre", Vector3::Zero());
        f.axis = readDirection(inflow, "axis");
        // Any direction normal to the axis will do when none is given:
        // only radii and speeds are used.
        f.reference = readReferenceDirection(inflow, f.axis);
        f.r0 = readRange(inflow, "radialRange").second;
        const auto [zLo, zHi] = readRange(inflow, "axialRange");
        f.h0 = zHi - zLo;
        f.u0 = readPositive(inflow, "radialVelocity");
        f.omega = readPositive(inflow, "rpm")*2*pi/60;

        std::tie(f.rMin, f.rMax) = readRange(dict, "radialRange");
        f.binWidth = dict.getOrDefault<double>("binWidth", 4)*f.l0;
        if (!(f.binWidth > 0)) dict.fail("binWidth", "expected a bin width > 0 (in l0)");
        std::tie(f.zMin, f.zMax) = readRange(dict, "heightRange");
        return f;
    }
};

const FunctionObject::Selection::Add<FilmProfile> addFilmProfile;

} // namespace functionObjects
} // namespace sph
