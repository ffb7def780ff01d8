// What a template asks of an instance, read from its declaration: the argument form of the inspector and
// the library panel show this.
#pragma once

#include "document.h"

#include <string>
#include <vector>

namespace tp {

struct TemplateArgument {
    std::string name;
    bool required = false;
    Value defaultValue; // optional arguments: as written (may mention other arguments and `$name`)
    bool list =
        false; // takes a list (a list default, `construct.from`, `unpack`, or used whole: `children: $x`)
    bool node = false; // names a node (used in a `children` list or the template's view `children`)
};

std::vector<TemplateArgument> templateArguments(const TemplateDecl& t);
// "child*, count = 3, children[]*" : required ones starred, lists bracketed, defaults shown.
std::string signatureText(const std::vector<TemplateArgument>& args);

} // namespace tp
