#include "functionObjects/postProcess.hpp"

#include "core/error/error.hpp"
#include "core/io/FieldIO.hpp"
#include "core/io/WriteOptions.hpp"
#include "functionObjects/FunctionObjectList.hpp"
#include "post/io/PostProcessingFile.hpp"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace sph
{

namespace
{

// names null: all of controlDict's functions; check: end with the objects'
// checks.
void runOnWrittenTimes
(
    const Application& app,
    const std::vector<std::string>* names,
    const std::function<void(Dictionary&)>& amend,
    bool check
)
{
    const fs::path& caseDir = app.casePath();
    const fs::path controlDictFile = caseDir/"system"/"controlDict";
    const Dictionary controlDict = fs::exists(controlDictFile)
        ? Dictionary::fromFile(controlDictFile) : Dictionary("controlDict");
    const std::vector<TimeInstant> times = app.selectedTimes();

    FunctionObject::Context context;
    context.caseDir = caseDir;
    context.startTime = times.front().name;
    context.cloudName = app.cloudName();
    context.fieldFormat = WriteOptions::fromControlDict(controlDict);

    FunctionObjectList functions = names
        ? FunctionObjectList(controlDict, *names, context, amend)
        : FunctionObjectList(controlDict, context);
    if (functions.empty())
    {
        throw Error("no function object to run: " + controlDictFile.string()
                    + " has no functions { } and no -func was given");
    }

    for (const TimeInstant& t : times)
    {
        const auto start = std::chrono::steady_clock::now();
        const ParticleCloud cloud = readCloudFields(cloudPath(caseDir, t.name, context.cloudName));
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::cout << "\nTime = " << t.name << "    (read " << cloud.size() << " particles in "
                  << formatFixed(seconds, 3) << " s)\n";
        functions.executeAll(cloud, t);
    }
    functions.end();
    if (check)
    {
        functions.check();
    }
}

void addCheckOption(Application& app)
{
    app.options().add_options()
        ("check", "exit with status 1 if the results differ from their reference by more"
            " than the limits of the function object's dictionary");
}

} // namespace

void addPostProcessOptions(Application& app)
{
    app.addTimeOptions();
    app.addCloudOption();
    app.options().add_options()
        ("func", po::value<std::vector<std::string>>()->composing()->value_name("NAME"),
            "run the function object NAME (an entry of controlDict's functions, or a type"
            " with system/<NAME>Dict); repeatable; default: all of controlDict's functions");
    addCheckOption(app);
}

void postProcess(const Application& app, const std::function<void(Dictionary&)>& amend)
{
    const auto names = app.found("func")
        ? std::optional(app.args()["func"].as<std::vector<std::string>>()) : std::nullopt;
    runOnWrittenTimes(app, names ? &*names : nullptr, amend, app.found("check"));
}

int runPostProcessUtility
(
    int argc,
    char* argv[],
    const std::string& type,
    const std::string& description,
    const std::function<void(Application&)>& options,
    const std::function<void(const Application&, Dictionary&)>& amend,
    const std::vector<std::string>& checkOptions
)
{
    Application app(type, description);
    app.addTimeOptions();
    app.addCloudOption();
    addCheckOption(app);
    if (options) options(app);
    return app.run(argc, argv, [&](Application& a)
    {
        const std::vector<std::string> names{type};
        bool check = a.found("check");
        for (const std::string& option : checkOptions) check = check || a.found(option);
        runOnWrittenTimes(a, &names, amend
            ? std::function<void(Dictionary&)>([&](Dictionary& d) { amend(a, d); })
            : nullptr, check);
    });
}

} // namespace sph
