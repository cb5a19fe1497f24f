#pragma once
// Labs register themselves by name, so one lab program runs one lab and the grader and the
// figure generator, which link every lab, can make any of them.
//
//   class DiffuseLab : public sandbox::Lab { ... };
//   SANDBOX_LAB(DiffuseLab)
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/app.h"
#include "core/error.h"

namespace sandbox {

using LabFactory = std::function<std::unique_ptr<Lab>()>;

bool registerLab(LabFactory factory);
std::vector<std::string> registeredLabs();  // their name()s, sorted
// Throws UsageError naming the lab and the known ones.
std::unique_ptr<Lab> makeLab(const std::string& name);

}  // namespace sandbox

#define SANDBOX_LAB(LabClass)                                      \
    namespace {                                                    \
    const bool kRegistered##LabClass =                             \
        sandbox::registerLab([] { return std::make_unique<LabClass>(); }); \
    }
