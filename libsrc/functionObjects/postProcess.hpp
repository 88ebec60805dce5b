/*---------------------------------------------------------------------------*\
Description
    Function objects on written time folders: the body of the postProcess
    application, of `sphFoam -postProcess` and of every post-processing
    utility (a utility is `postProcess -func <its type>`).

Usage
    \verbatim
    postProcess [-case DIR] [-time RANGES | -latestTime] [-noZero] [-cloud NAME]
                [-func NAME ...] [-check]
    \endverbatim
    Without -func: every object of controlDict's functions. -check: exit
    status 1 when an object's results differ from its reference by more
    than its limits.
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/app/Application.hpp"

#include <functional>
#include <string>
#include <vector>

namespace sph
{

class Dictionary;

//- -func, -check, and the time and cloud options.
void addPostProcessOptions(Application& app);

//- The objects -func names (or all of controlDict's) on the selected
//  times. amend, if given, edits each object's dictionary before the
//  object reads it (a utility's own options).
void postProcess(const Application& app,
                 const std::function<void(Dictionary&)>& amend = nullptr);

//- main() of a post-processing utility: postProcess -func type, with the
//  utility's extra options added by `options` and applied by `amend`;
//  checkOptions are those of them that end with the check as -check does
//  (amend tells the object what to check).
int runPostProcessUtility(int argc, char* argv[], const std::string& type,
                          const std::string& description,
                          const std::function<void(Application&)>& options = nullptr,
                          const std::function<void(const Application&, Dictionary&)>& amend
                              = nullptr,
                          const std::vector<std::string>& checkOptions = {});

} // namespace sph
