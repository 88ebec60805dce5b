/*---------------------------------------------------------------------------*\
Application
    surgeFront

Description
    postProcess -func surgeFront: the surge front of a dam break at each
    selected time against Martin & Moyce's Table 2, also with the
    experiment's release lag. What it writes and its entries:
    libsrc/functionObjects/SurgeFront.cpp and
    libsrc/post/surge/SurgeFront.hpp. With -check the exit status is 1
    when the max error exceeds maxRelativeError, with -checkWithLag when
    the one with releaseLag does.

Usage
    \verbatim
    surgeFront [-case DIR] [-time RANGES | -latestTime] [-noZero] [-cloud NAME]
               [-columnWidth A] [-wallPosition X] [-check] [-checkWithLag]
    \endverbatim
    Entries from controlDict's functions { surgeFront { ... } } or from
    system/surgeFrontDict (optional when -columnWidth is given); the
    options set the entries columnWidth, wallPosition and checkWithLag.
\*---------------------------------------------------------------------------*/

#include "core/app/Application.hpp"
#include "core/dictionary/Dictionary.hpp"
#include "functionObjects/postProcess.hpp"

#include <sstream>

namespace po = boost::program_options;

int main(int argc, char* argv[])
{
    return sph::runPostProcessUtility(argc, argv, "surgeFront",
        "Surge front of a dam break against Martin & Moyce (1952):"
        " postProcessing/surgeFront/<t0>/{surgeFront,martinMoyce}.dat",
        [](sph::Application& app)
        {
            app.options().add_options()
                ("columnWidth", po::value<double>()->value_name("A"),
                    "width a of the initial column [m] (overrides system/surgeFrontDict)")
                ("wallPosition", po::value<double>()->value_name("X"),
                    "x of the wall behind the column [m] (overrides system/surgeFrontDict)")
                ("checkWithLag", "exit with status 1 if the max error with the experiment's"
                    " release lag (releaseLag of system/surgeFrontDict) exceeds"
                    " maxRelativeError");
        },
        [](const sph::Application& app, sph::Dictionary& dict)
        {
            for (const char* option : {"columnWidth", "wallPosition"})
            {
                if (!app.found(option)) continue;
                std::ostringstream value;
                value.precision(17);
                value << app.args()[option].as<double>();
                dict.add(option, value.str());
            }
            // -checkWithLag alone checks only the front with the lag.
            if (app.found("checkWithLag"))
            {
                dict.add("checkWithLag", "yes");
                if (!app.found("check")) dict.add("checkWithoutLag", "no");
            }
        },
        {"checkWithLag"});
}
