#pragma once
// The parameter table's texts in the user's language: the labels, groups and stage titles
// of core/pipeline/parameter_table.hpp, translated in the context "wl::params". Core has no
// Qt, so the texts are listed for lupdate in parameter_texts.cpp (a test keeps that list
// and the table in step); the help texts stay English, as in the CLI and the docs.
#include <QString>
#include <string>
#include <vector>

namespace wl::widgets {

// The English texts lupdate sees (QT_TRANSLATE_NOOP), in no particular order.
const std::vector<const char*>& parameterTexts();
// A label, group or stage title of the table, translated (the English text when the
// language has none).
QString parameterText(const std::string& english);

}  // namespace wl::widgets
