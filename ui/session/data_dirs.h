// Where the bundled examples and the built-in templates are on disk. Installed, they are beside the
// program (PREFIX/bin/treeplate finds PREFIX/share/treeplate, wherever PREFIX is, so an unpacked .deb works
// too); run from a build, they are the source tree's resources/. The templates are also compiled in
// (core/builtin_templates.h): the folder is for reading and copying them.
#pragma once

#include <QString>

namespace tp::ui {

// The folder holding examples/ and templates/, the first found of: PROGRAM_DIR/../share/treeplate, the
// source tree's resources/ this program was built from, treeplate/ in the XDG data folders. Empty when
// none has them.
QString dataDir();

// dataDir()'s examples/ and templates/ (empty when dataDir() is).
QString examplesDir();
QString templatesDir();

} // namespace tp::ui
