#pragma once
/// The replay page template (orchestrator/replay_page.html), embedded at build time by
/// orchestrator/CMakeLists.txt from replay_page_template.cpp.in. Its one "__REPLAY_DATA__" is
/// where orchestrator/replay_page.cpp puts the run's data.

#include <string_view>

namespace swarm::orchestrator {

/// The whole template text.
std::string_view ReplayPageTemplate();

}  // namespace swarm::orchestrator
