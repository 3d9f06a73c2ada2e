#pragma once
// The monitor's page (page/monitor.html: HTML, CSS and JavaScript in one file, no external
// assets), built into the binary by Embed.cmake.
#include <string_view>

namespace scc::monitor {

std::string_view pageHtml();

}  // namespace scc::monitor
