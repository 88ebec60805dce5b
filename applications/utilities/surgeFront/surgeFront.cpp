/*---------------------------------------------------------------------------*\
Application
    surgeFront

Description
    The surge front of a dam break for each selected time, in Martin and
    Moyce's variables Z = (x_front - x_wall)/a and T = t sqrt(2 g/a), and
    its comparison with their Table 2 (column of width a, height 2a).

    The front is the largest x over fluid particles with at least
    minNeighbours fluid neighbours within neighbourRadius l0, plus l0/2
    (see libsrc/post/surge/SurgeFront.hpp). Writes
        postProcessing/surgeFront/<t0>/surgeFront.dat     Time xFront T Z
        postProcessing/surgeFront/<t0>/martinMoyce.dat    T Zref Z relativeError
    with t0 the first selected time, and prints the comparison and the max
    and mean relative error for T <= TmaxError; then the same with the
    experiment's release lag releaseLag (the computed Z at T - Delta T:
    the column took a while to be released, so the experiment's time
    origin is earlier than its front's start), and, for information, with
    the lag that fits best (bestReleaseLag). With -check the exit status
    is 1 when the max error exceeds maxRelativeError, with -checkWithLag
    when the one with releaseLag does.

Usage
    \verbatim
    surgeFront [-case DIR] [-time RANGES | -latestTime] [-noZero]
               [-columnWidth A] [-wallPosition X] [-check] [-checkWithLag]
    \endverbatim

    system/surgeFrontDict (optional when -columnWidth is given; options win):
    \verbatim
    columnWidth      0.05715;   // a [m]
    wallPosition     0;         // x of the wall behind the column [m]
    minNeighbours    3;         // optional
    neighbourRadius  1.5;       // optional, in l0
    TmaxError        2.5;       // optional: errors are summarised up to this T
    maxRelativeError 0.1;       // optional: the -check limit
    releaseLag       0.175;     // optional (-checkWithLag needs it): Delta T
    \endverbatim
    g is |constant/g|, l0 the particleSpacing of constant/sphProperties.
\*---------------------------------------------------------------------------*/

#include "core/app/Application.hpp"
#include "core/dictionary/Dictionary.hpp"
#include "core/error/error.hpp"
#include "core/io/FieldIO.hpp"
#include "post/io/PostProcessingFile.hpp"
#include "sph/case/CaseConstants.hpp"
#include "post/surge/SurgeFront.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace
{

struct Settings
{
    sph::SurgeFrontSettings front;
    sph::scalar a = 0;
    sph::scalar wall = 0;
    sph::scalar TmaxError = 2.5;
    sph::scalar maxRelativeError = 0.1;
    std::optional<sph::scalar> releaseLag;
    sph::scalar g = 0;
};

Settings readSettings(const sph::Application& app)
{
    const sph::CaseConstants constants = sph::readCaseConstants(app.casePath());
    Settings s;
    s.front.l0 = constants.l0;
    s.g = constants.g.norm();
    if (!(s.g > 0))
    {
        throw sph::Error("constant/g is zero or missing: T = t sqrt(2 g/a)"
                         " needs gravity");
    }

    const fs::path dictFile = app.casePath()/"system"/"surgeFrontDict";
    std::optional<sph::Dictionary> dict;
    if (fs::exists(dictFile)) dict = sph::Dictionary::fromFile(dictFile);

    if (app.found("columnWidth"))
    {
        s.a = app.args()["columnWidth"].as<double>();
    }
    else if (dict)
    {
        s.a = dict->get<double>("columnWidth");
    }
    else
    {
        throw sph::Error("give the column width a with -columnWidth or in "
                         + dictFile.string());
    }
    if (!(s.a > 0)) throw sph::Error("the column width a must be > 0");

    if (dict)
    {
        s.wall = dict->getOrDefault<double>("wallPosition", 0);
        s.front.minNeighbours = dict->getOrDefault<int>("minNeighbours", 3);
        s.front.neighbourRadius = dict->getOrDefault<double>("neighbourRadius", 1.5);
        s.TmaxError = dict->getOrDefault<double>("TmaxError", 2.5);
        s.maxRelativeError = dict->getOrDefault<double>("maxRelativeError", 0.1);
        if (dict->found("releaseLag"))
        {
            s.releaseLag = dict->get<double>("releaseLag");
            if (!(*s.releaseLag >= 0))
            {
                throw sph::Error(dictFile.string() + ": releaseLag must be >= 0 (a lag in T),"
                                 " not " + sph::formatFixed(*s.releaseLag, 3));
            }
        }
        // An entry the option overrides is not a typo: keep it out of the
        // unused-keyword report.
        if (app.found("columnWidth")) dict->findEntry("columnWidth");
        sph::reportUnused(*dict);
    }
    if (app.found("wallPosition")) s.wall = app.args()["wallPosition"].as<double>();
    return s;
}

//- The exit status of -check and -checkWithLag: throws unless the
//  comparison has points and its max error is within maxRelativeError.
void requireWithin(const std::string& option, const sph::FrontErrorSummary& e,
                   const std::string& comparison, const Settings& s)
{
    if (e.points == 0)
    {
        throw sph::Error(option + ": no reference point with T <= " + sph::formatFixed(s.TmaxError, 2)
                         + " inside the computed times" + comparison);
    }
    if (!(e.maxRelative <= s.maxRelativeError))
    {
        throw sph::Error(option + ": max |error| " + sph::formatFixed(100*e.maxRelative, 1) + " %"
                         + comparison + " exceeds " + sph::formatFixed(100*s.maxRelativeError, 1) + " %");
    }
    std::cout << "check passed: max |error|" << comparison << " within "
              << sph::formatFixed(100*s.maxRelativeError, 1) << " %\n";
}

void run(sph::Application& app)
{
    const Settings s = readSettings(app);
    const auto times = app.selectedTimes();
    const std::string cloudName = app.cloudName();
    const sph::scalar timeScale = std::sqrt(2*s.g/s.a);

    std::cout << "Surge front: a = " << s.a << " m, wall at x = " << s.wall
              << " m, g = " << s.g << " m/s^2, l0 = " << s.front.l0 << " m\n"
              << "    front: largest x of fluid particles with >= "
              << s.front.minNeighbours << " fluid neighbours within "
              << s.front.neighbourRadius << " l0, plus l0/2\n\n";

    sph::PostProcessingFile dat(app.casePath(), "surgeFront", times.front().name,
                                "surgeFront.dat", {"Time", "xFront", "T", "Z"});
    std::ostringstream settings;
    settings << "a = " << s.a << " m, wall x = " << s.wall << " m, g = " << s.g
             << " m/s^2, l0 = " << s.front.l0 << " m; Z = (xFront - wall)/a,"
             << " T = t sqrt(2 g/a)";
    dat.comment(settings.str());
    dat.comment("front: largest x of fluid particles with >= "
                + std::to_string(s.front.minNeighbours) + " fluid neighbours within "
                + sph::formatFixed(s.front.neighbourRadius, 2) + " l0, plus l0/2");

    std::vector<sph::scalar> T, Z;
    for (const sph::TimeInstant& t : times)
    {
        const sph::ParticleCloud cloud =
            sph::readCloudFields(sph::cloudPath(app.casePath(), t.name, cloudName));
        const sph::scalar x = sph::surgeFront(cloud, s.front);
        T.push_back(t.value*timeScale);
        Z.push_back((x - s.wall)/s.a);
        dat.row({t.value, x, T.back(), Z.back()});
        std::cout << "Time = " << t.name << "    xFront = " << x
                  << "    T = " << sph::formatFixed(T.back(), 3) << "    Z = " << sph::formatFixed(Z.back(), 3) << "\n";
    }
    dat.close();

    const auto rows = sph::compareFront(T, Z, sph::martinMoyce1952());
    const auto summary = sph::summariseFrontError(rows, s.TmaxError);
    const sph::ReleaseLag bestLag = sph::bestReleaseLag(T, Z, sph::martinMoyce1952(), s.TmaxError);
    auto lagText = [&](const std::string& which, sph::scalar lag, const sph::FrontErrorSummary& e)
    {
        std::ostringstream text;
        text << which << " Delta T = " << sph::formatFixed(lag, 3) << " ("
             << sph::formatFixed(1e3*lag/timeScale, 1) << " ms), T <= " << s.TmaxError
             << ": max |error| " << sph::formatFixed(100*e.maxRelative, 1)
             << " %, mean |error| " << sph::formatFixed(100*e.meanRelative, 1) << " %";
        return text.str();
    };
    std::vector<std::string> lagLines;
    std::optional<sph::FrontErrorSummary> withLag;
    if (s.releaseLag)
    {
        withLag = sph::summariseFrontError(
            sph::compareFrontWithLag(T, Z, sph::martinMoyce1952(), *s.releaseLag), s.TmaxError);
        if (withLag->points > 0)
        {
            lagLines.push_back(lagText("with the experiment's release lag (releaseLag)", *s.releaseLag,
                                       *withLag) + " (the computed Z at T - Delta T; -checkWithLag)");
        }
    }
    if (summary.points > 0)
    {
        lagLines.push_back(lagText("with the release lag that fits best,", bestLag.lag, bestLag.error)
                           + " (information; no check uses it)");
    }
    sph::PostProcessingFile cmp(app.casePath(), "surgeFront", times.front().name,
                                "martinMoyce.dat", {"T", "Zref", "Z", "relativeError"});
    cmp.comment("Martin & Moyce (1952) Table 2 (n^2 = 2) against the computed Z,"
                " interpolated linearly at the reference T");
    for (const std::string& line : lagLines) cmp.comment(line);
    for (const auto& r : rows) cmp.row({r.T, r.Zref, r.Z, r.relativeError});
    cmp.close();

    std::cout << "\nMartin & Moyce (1952), Table 2:\n"
              << "       T    Z(M&M)    Z(SPH)    error\n";
    for (const auto& r : rows)
    {
        std::cout << "    " << sph::formatFixed(r.T, 2) << "     " << sph::formatFixed(r.Zref, 2) << "      "
                  << sph::formatFixed(r.Z, 3) << "    " << (r.relativeError >= 0 ? "+" : "")
                  << sph::formatFixed(100*r.relativeError, 1) << " %\n";
    }
    if (summary.points > 0)
    {
        std::cout << "\nFor T <= " << s.TmaxError << " (" << summary.points
                  << " points): max |error| " << sph::formatFixed(100*summary.maxRelative, 1)
                  << " %, mean |error| " << sph::formatFixed(100*summary.meanRelative, 1) << " %\n";
    }
    else
    {
        std::cout << "\nNo reference point with T <= " << s.TmaxError
                  << " inside the computed times\n";
    }
    for (const std::string& line : lagLines) std::cout << "    " << line << "\n";
    std::cout << "\nwriting " << fs::relative(dat.path(), app.casePath()).string()
              << "\nwriting " << fs::relative(cmp.path(), app.casePath()).string() << "\n";

    if (app.found("check")) requireWithin("-check", summary, "", s);
    if (app.found("checkWithLag"))
    {
        if (!withLag)
        {
            throw sph::Error("-checkWithLag: no releaseLag in "
                             + (app.casePath()/"system"/"surgeFrontDict").string()
                             + " (the experiment's release lag in T, e.g. releaseLag 0.175;)");
        }
        requireWithin("-checkWithLag", *withLag,
                      " with releaseLag " + sph::formatFixed(*s.releaseLag, 3), s);
    }
}

} // namespace

int main(int argc, char* argv[])
{
    sph::Application app("surgeFront",
        "Surge front of a dam break against Martin & Moyce (1952):"
        " postProcessing/surgeFront/<t0>/{surgeFront,martinMoyce}.dat");
    app.addTimeOptions();
    app.addCloudOption();
    app.options().add_options()
        ("columnWidth", po::value<double>()->value_name("A"),
            "width a of the initial column [m] (overrides system/surgeFrontDict)")
        ("wallPosition", po::value<double>()->value_name("X"),
            "x of the wall behind the column [m] (overrides system/surgeFrontDict)")
        ("check", "exit with status 1 if the max error for T <= TmaxError exceeds"
            " maxRelativeError")
        ("checkWithLag", "the same for the comparison with the experiment's release lag"
            " (releaseLag of system/surgeFrontDict)");
    return app.run(argc, argv, run);
}
