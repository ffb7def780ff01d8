// Saving a bundled example: the examples folder is the program's (read-only once installed), so Save on an
// example saves a copy where the user chooses, and the files the example reads from beside it go along:
// the imports and scripts in its folder, and its input samples (`NAME_input.yaml`), each at the same
// place relative to the copy. A file already there is kept, never overwritten (nor is the copy's own name
// given to one).
#pragma once

#include <QString>
#include <QStringList>

namespace tp {
struct Build;
}

namespace tp::ui {

// Whether `path` is in the bundled examples' folder, exampleDir() (the file need not exist yet).
bool isBundledExample(const QString& path);

struct CopiedCompanions {
    QStringList copied; // written beside the copy, as relative paths
    QStringList kept;   // already there, left as they were
    QString error;      // the first file that could not be written; empty when none
    QString copyTarget; // the copy's own path there (no companion is written over it)
};

// Copies what the example at `examplePath` reads from its folder (by `build`, its build) to the folder of
// `copyPath`, before the copy itself is written there.
CopiedCompanions copyExampleCompanions(const QString& examplePath, const Build* build,
                                       const QString& copyPath);

} // namespace tp::ui
