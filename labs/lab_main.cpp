// The main() of every lab program: runs the one lab linked into it (see SANDBOX_LAB).
#include <iostream>

#include "app/app.h"
#include "app/lab_registry.h"

int main(int argc, char** argv) {
    const std::vector<std::string> labs = sandbox::registeredLabs();
    if (labs.size() != 1) {
        std::cerr << "a lab program must link exactly one lab, this one has " << labs.size() << "\n";
        return int(sandbox::ExitCode::Failure);
    }
    return sandbox::runLab(sandbox::makeLab(labs.front()), argc, argv);
}
