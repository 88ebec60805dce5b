// surgeFront: the surge front of a dam break in Martin and Moyce's
// variables Z = (xFront - wall)/a and T = t sqrt(2 g/a), against their
// Table 2 (column of width a, height 2a; post/surge/SurgeFront.hpp: the
// front is the largest x over fluid particles with at least minNeighbours
// fluid neighbours within neighbourRadius l0, plus l0/2). Writes, with t0
// the first time it runs at,
//     postProcessing/<name>/<t0>/surgeFront.dat     Time xFront T Z
// and at the end
//     postProcessing/<name>/<t0>/martinMoyce.dat    T Zref Z relativeError
// with the max and mean relative error for T <= TmaxError printed; then
// the same with the experiment's release lag releaseLag (the computed Z at
// T - Delta T: its column took a while to be released), and, for
// information, with the lag that fits best. check: the max error of the
// front as computed (checkWithoutLag) and of the front with releaseLag
// (checkWithLag) within maxRelativeError. g is |constant/g|.
//
//     columnWidth      0.05715;   // a [m]
//     wallPosition     0;         // x of the wall behind the column [m]
//     minNeighbours    3;
//     neighbourRadius  1.5;       // [l0]
//     TmaxError        2.5;       // errors are summarised up to this T
//     maxRelativeError 0.1;       // the check's limit
//     releaseLag       0.175;     // optional: Delta T (checkWithLag needs it)
//     checkWithoutLag  yes;       // what the check compares (surgeFront
//     checkWithLag     no;        //   -check and -checkWithLag set them)

#include "core/error/error.hpp"
#include "functionObjects/FunctionObject.hpp"
#include "post/io/PostProcessingFile.hpp"
#include "post/surge/SurgeFront.hpp"
#include "sph/case/CaseConstants.hpp"

#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;

namespace sph
{
namespace functionObjects
{

class SurgeFront final : public FunctionObject
{
public:
    static constexpr const char* typeName = "surgeFront";

    SurgeFront(const std::string& name, const Dictionary& dict, const Context& context)
    :
        FunctionObject(name, context),
        dictName_(dict.name()),
        s_(readSettings(dict)),
        timeScale_(std::sqrt(2*s_.g/s_.a)),
        dat_(caseDir(), name, context.startTime, "surgeFront.dat", {"Time", "xFront", "T", "Z"},
             8, PostProcessingFile::Writing::rowByRow)
    {
        std::cout << "Surge front: a = " << s_.a << " m, wall at x = " << s_.wall
                  << " m, g = " << s_.g << " m/s^2, l0 = " << s_.front.l0 << " m\n"
                  << "    front: largest x of fluid particles with >= "
                  << s_.front.minNeighbours << " fluid neighbours within "
                  << s_.front.neighbourRadius << " l0, plus l0/2\n\n";

        std::ostringstream settings;
        settings << "a = " << s_.a << " m, wall x = " << s_.wall << " m, g = " << s_.g
                 << " m/s^2, l0 = " << s_.front.l0 << " m; Z = (xFront - wall)/a,"
                 << " T = t sqrt(2 g/a)";
        dat_.comment(settings.str());
        dat_.comment("front: largest x of fluid particles with >= "
                     + std::to_string(s_.front.minNeighbours) + " fluid neighbours within "
                     + formatFixed(s_.front.neighbourRadius, 2) + " l0, plus l0/2");
    }

    void execute(const ParticleCloud& cloud, const TimeInstant& t, bool) override
    {
        const scalar x = surgeFront(cloud, s_.front);
        T_.push_back(t.value*timeScale_);
        Z_.push_back((x - s_.wall)/s_.a);
        dat_.row({t.value, x, T_.back(), Z_.back()});
        std::cout << name() << ": xFront = " << x << "    T = " << formatFixed(T_.back(), 3)
                  << "    Z = " << formatFixed(Z_.back(), 3) << "\n";
    }

    void end() override
    {
        dat_.close();

        const auto rows = compareFront(T_, Z_, martinMoyce1952());
        summary_ = summariseFrontError(rows, s_.TmaxError);
        const ReleaseLag bestLag = bestReleaseLag(T_, Z_, martinMoyce1952(), s_.TmaxError);
        auto lagText = [&](const std::string& which, scalar lag, const FrontErrorSummary& e)
        {
            std::ostringstream text;
            text << which << " Delta T = " << formatFixed(lag, 3) << " ("
                 << formatFixed(1e3*lag/timeScale_, 1) << " ms), T <= " << s_.TmaxError
                 << ": max |error| " << formatFixed(100*e.maxRelative, 1)
                 << " %, mean |error| " << formatFixed(100*e.meanRelative, 1) << " %";
            return text.str();
        };
        std::vector<std::string> lagLines;
        if (s_.releaseLag)
        {
            withLag_ = summariseFrontError(
                compareFrontWithLag(T_, Z_, martinMoyce1952(), *s_.releaseLag), s_.TmaxError);
            if (withLag_->points > 0)
            {
                lagLines.push_back(lagText("with the experiment's release lag (releaseLag)",
                                           *s_.releaseLag, *withLag_)
                                   + " (the computed Z at T - Delta T; -checkWithLag)");
            }
        }
        if (summary_.points > 0)
        {
            lagLines.push_back(lagText("with the release lag that fits best,", bestLag.lag,
                                       bestLag.error) + " (information; no check uses it)");
        }
        PostProcessingFile cmp(caseDir(), name(), context().startTime, "martinMoyce.dat",
                               {"T", "Zref", "Z", "relativeError"});
        cmp.comment("Martin & Moyce (1952) Table 2 (n^2 = 2) against the computed Z,"
                    " interpolated linearly at the reference T");
        for (const std::string& line : lagLines) cmp.comment(line);
        for (const auto& r : rows) cmp.row({r.T, r.Zref, r.Z, r.relativeError});
        cmp.close();

        std::cout << "\nMartin & Moyce (1952), Table 2:\n"
                  << "       T    Z(M&M)    Z(SPH)    error\n";
        for (const auto& r : rows)
        {
            std::cout << "    " << formatFixed(r.T, 2) << "     " << formatFixed(r.Zref, 2)
                      << "      " << formatFixed(r.Z, 3) << "    "
                      << (r.relativeError >= 0 ? "+" : "")
                      << formatFixed(100*r.relativeError, 1) << " %\n";
        }
        if (summary_.points > 0)
        {
            std::cout << "\nFor T <= " << s_.TmaxError << " (" << summary_.points
                      << " points): max |error| " << formatFixed(100*summary_.maxRelative, 1)
                      << " %, mean |error| " << formatFixed(100*summary_.meanRelative, 1)
                      << " %\n";
        }
        else
        {
            std::cout << "\nNo reference point with T <= " << s_.TmaxError
                      << " inside the computed times\n";
        }
        for (const std::string& line : lagLines) std::cout << "    " << line << "\n";
        std::cout << "\nwriting " << fs::relative(dat_.path(), caseDir()).string()
                  << "\nwriting " << fs::relative(cmp.path(), caseDir()).string() << "\n";
    }

    void check() const override
    {
        std::string failures;
        auto add = [&](const std::string& failure)
        {
            if (!failure.empty()) failures += (failures.empty() ? "" : "; ") + failure;
        };
        if (s_.checkWithoutLag) add(failure(summary_, ""));
        if (s_.checkWithLag)
        {
            add(withLag_
                ? failure(*withLag_, " with releaseLag " + formatFixed(*s_.releaseLag, 3))
                : "no releaseLag in " + dictName_ + " for checkWithLag (the experiment's"
                  " release lag in T, e.g. releaseLag 0.175;)");
        }
        if (!failures.empty()) throw Error(failures);
    }

private:
    struct Settings
    {
        SurgeFrontSettings front;
        scalar a = 0;
        scalar wall = 0;
        scalar TmaxError = 2.5;
        scalar maxRelativeError = 0.1;
        std::optional<scalar> releaseLag;
        scalar g = 0;
        bool checkWithoutLag = true;
        bool checkWithLag = false;
    };

    std::string dictName_;
    Settings s_;
    scalar timeScale_;
    PostProcessingFile dat_;
    std::vector<scalar> T_, Z_;
    FrontErrorSummary summary_;
    std::optional<FrontErrorSummary> withLag_;

    Settings readSettings(const Dictionary& dict) const
    {
        const CaseConstants constants = readCaseConstants(caseDir());
        Settings s;
        s.front.l0 = constants.l0;
        s.g = constants.g.norm();
        if (!(s.g > 0))
        {
            throw Error("constant/g is zero or missing: T = t sqrt(2 g/a) needs gravity");
        }
        if (!dict.found("columnWidth"))
        {
            dict.fail("columnWidth", "the width a of the column [m] is missing"
                      " (surgeFront -columnWidth A gives it too)");
        }
        s.a = dict.get<double>("columnWidth");
        if (!(s.a > 0)) dict.fail("columnWidth", "expected a width a > 0 [m]");
        s.wall = dict.getOrDefault<double>("wallPosition", 0);
        s.front.minNeighbours = dict.getOrDefault<int>("minNeighbours", 3);
        s.front.neighbourRadius = dict.getOrDefault<double>("neighbourRadius", 1.5);
        s.TmaxError = dict.getOrDefault<double>("TmaxError", 2.5);
        s.maxRelativeError = dict.getOrDefault<double>("maxRelativeError", 0.1);
        s.releaseLag = dict.getOptional<double>("releaseLag");
        if (s.releaseLag && !(*s.releaseLag >= 0))
        {
            dict.fail("releaseLag", "expected a lag in T >= 0");
        }
        s.checkWithoutLag = dict.getOrDefault<bool>("checkWithoutLag", true);
        s.checkWithLag = dict.getOrDefault<bool>("checkWithLag", false);
        return s;
    }

    //- Why the comparison fails the check (no point, or its max error
    //  beyond maxRelativeError); empty when it passes.
    std::string failure(const FrontErrorSummary& e, const std::string& comparison) const
    {
        if (e.points == 0)
        {
            return "no reference point with T <= " + formatFixed(s_.TmaxError, 2)
                 + " inside the computed times" + comparison;
        }
        if (!(e.maxRelative <= s_.maxRelativeError))
        {
            return "max |error| " + formatFixed(100*e.maxRelative, 1) + " %" + comparison
                 + " exceeds " + formatFixed(100*s_.maxRelativeError, 1) + " %";
        }
        return "";
    }
};

const FunctionObject::Selection::Add<SurgeFront> addSurgeFront;

} // namespace functionObjects
} // namespace sph
