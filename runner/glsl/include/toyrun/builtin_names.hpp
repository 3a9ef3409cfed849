// The names of the built-in channel inputs ("builtin://NAME"), shared by the --channelN flags,
// the in-file directives and the manifest. The pixels themselves live elsewhere; this only says
// which names exist and what kind of channel each one is.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "toyrun/channel.hpp"

namespace toyrun {

inline constexpr std::string_view kBuiltinPrefix = "builtin://";

// True when `source` starts with "builtin://" (known name or not).
bool is_builtin_source(std::string_view source);

// The channel type of a known built-in: "builtin://sky" and "builtin://faces" (a debug cube
// whose faces have distinct colours) are cube maps, "builtin://noise" (RGBA noise) and
// "builtin://checker" are 2D. nullopt for an unknown name or a source that is not a built-in.
std::optional<ChannelType> builtin_channel_type(std::string_view source);

// "builtin://sky, builtin://noise, ..." for error messages.
std::string known_builtin_names();

}  // namespace toyrun
