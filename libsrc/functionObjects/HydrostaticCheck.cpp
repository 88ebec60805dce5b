// hydrostaticCheck: how far the liquid of a tank is from rest
// (post/hydrostatic/HydrostaticState.hpp): the largest fluid speed against
// sqrt(g H), the density error (the largest compression anywhere and the
// largest |rho - rho0|/rho0 of the particles deeper than surfaceLayer below
// the surface) and the flatness of the free surface (the spread of the
// columns' surface heights, in l0). Writes, with t0 the first time it runs
// at,
//     postProcessing/<name>/<t0>/hydrostaticCheck.dat
//         Time fluidParticles depth maxSpeed speedRatio maxCompression
//         maxDensityError meanDensityError flatness
// check: no time it ran at exceeds any of the limits.
//
//     columnWidth         2;      // surface columns, in l0
//     surfaceLayer        3;      // the surface particles' layer, in l0
//     maxSpeedRatio       0.01;   // the check's limits: max speed/sqrt(g H),
//     maxDensityError     0.01;   //   max |rho - rho0|/rho0,
//     maxFlatness         0.5;    //   surface spread in l0

#include "core/error/error.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "post/hydrostatic/HydrostaticState.hpp"
#include "post/io/PostProcessingFile.hpp"
#include "sph/case/CaseConstants.hpp"

#include <cstdio>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;

namespace sph
{
namespace functionObjects
{

class HydrostaticCheck final : public FunctionObject
{
public:
    static constexpr const char* typeName = "hydrostaticCheck";

    HydrostaticCheck(const std::string& name, const Dictionary& dict, const Context& context)
    :
        FunctionObject(name, context),
        constants_(readCaseConstants(caseDir())),
        columnWidth_(dict.getOrDefault<double>("columnWidth", 2)),
        surfaceLayer_(dict.getOrDefault<double>("surfaceLayer", 3)),
        maxSpeedRatio_(dict.getOrDefault<double>("maxSpeedRatio", 0.01)),
        maxDensityError_(dict.getOrDefault<double>("maxDensityError", 0.01)),
        maxFlatness_(dict.getOrDefault<double>("maxFlatness", 0.5)),
        dat_(caseDir(), name, context.startTime, "hydrostaticCheck.dat",
             {"Time", "fluidParticles", "depth", "maxSpeed", "speedRatio",
              "maxCompression", "maxDensityError", "meanDensityError", "flatness"},
             8, PostProcessingFile::Writing::rowByRow)
    {
        std::ostringstream settings;
        settings << "rho0 = " << constants_.rho0 << " kg/m^3, l0 = " << constants_.l0
                 << " m, |g| = " << constants_.g.norm() << " m/s^2; speedRatio = maxSpeed/"
                 << "sqrt(g depth); flatness: spread of the surface heights of columns "
                 << columnWidth_ << " l0 wide, in l0; density error: max compression"
                 << " and |rho - rho0|/rho0 deeper than " << surfaceLayer_ << " l0";
        dat_.comment(settings.str());
        std::cout << settings.str() << "\n\n";
    }

    void execute(const ParticleCloud& cloud, const TimeInstant& t, bool) override
    {
        const HydrostaticState last =
            hydrostaticState(cloud, constants_.rho0, constants_.l0, constants_.g,
                             columnWidth_, surfaceLayer_);
        // A NaN counts as the worst and stays.
        auto worse = [](double a, double b) { return b == b && !(a <= b); };
        if (times_ == 0 || worse(last.speedRatio, worst_.speedRatio))
        {
            worst_.speedRatio = last.speedRatio;
            worstSpeedTime_ = t.name;
        }
        if (times_ == 0 || worse(last.maxDensityError, worst_.maxDensityError))
        {
            worst_.maxDensityError = last.maxDensityError;
            worstDensityTime_ = t.name;
        }
        if (times_ == 0 || worse(last.flatness, worst_.flatness))
        {
            worst_.flatness = last.flatness;
            worstFlatnessTime_ = t.name;
        }
        if (times_ == 0) firstTime_ = t.name;
        lastTime_ = t.name;
        ++times_;

        dat_.row({t.value, double(last.fluidParticles), last.depth, last.maxSpeed,
                  last.speedRatio, last.maxCompression, last.maxDensityError,
                  last.meanDensityError, last.flatness});
        char line[200];
        std::snprintf(line, sizeof(line), ": %zu fluid particles, depth %.5f m,"
                      " speed/sqrt(gH) %.3e, max drho/rho0 %.3e, mean %.3e, flatness %.3f l0",
                      last.fluidParticles, last.depth, last.speedRatio,
                      last.maxDensityError, last.meanDensityError, last.flatness);
        std::cout << name() << line << "\n";
    }

    void end() override
    {
        dat_.close();
        std::cout << "\nwriting " << fs::relative(dat_.path(), caseDir()).string() << "\n";
    }

    void check() const override
    {
        std::ostringstream failed;
        if (!(worst_.speedRatio <= maxSpeedRatio_))
        {
            failed << " speed/sqrt(gH) " << worst_.speedRatio << " > " << maxSpeedRatio_
                   << " at " << worstSpeedTime_ << ";";
        }
        if (!(worst_.maxDensityError <= maxDensityError_))
        {
            failed << " max density error " << worst_.maxDensityError << " > "
                   << maxDensityError_ << " at " << worstDensityTime_ << ";";
        }
        if (!(worst_.flatness <= maxFlatness_))
        {
            failed << " surface spread " << worst_.flatness << " l0 > " << maxFlatness_
                   << " l0 at " << worstFlatnessTime_ << ";";
        }
        if (!failed.str().empty())
        {
            const std::string range = times_ == 1
                ? "at time " + firstTime_
                : "over times " + firstTime_ + " to " + lastTime_;
            throw Error(range + ":" + failed.str());
        }
    }

private:
    CaseConstants constants_;
    scalar columnWidth_;
    scalar surfaceLayer_;
    scalar maxSpeedRatio_;
    scalar maxDensityError_;
    scalar maxFlatness_;
    PostProcessingFile dat_;

    // The worst of each quantity over the times so far, and where.
    HydrostaticState worst_;
    std::string worstSpeedTime_, worstDensityTime_, worstFlatnessTime_;
    std::string firstTime_, lastTime_;
    long times_ = 0;
};

const FunctionObject::Selection::Add<HydrostaticCheck> addHydrostaticCheck;

} // namespace functionObjects
} // namespace sph
