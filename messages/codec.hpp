#pragma once
// The one field-level codec of the network's typed messages (messages/network.hpp): every
// field of every message, in the order messages/message_fields.hpp lists them, as the record's
// compact binary (lossless: decoding gives the message back, field for field) and as JSON text
// (`labansim record print`, the trace's args). docs/record.md gives the layout.
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "messages/network.hpp"
#include "support/result.hpp"

namespace labansim::messages {

/// Appends the binary encoding of `m`'s fields (not its type: NetworkMessage::index()) to `out`.
void encode(const NetworkMessage& m, std::string& out);
/// The message of type `type` (a NetworkMessage index) whose fields are all of `bytes`.
/// `standard`: the figure's standard body, on which a QueryReply's segment and snapshot are
/// rebuilt (nullptr: the default figure's, enough for their JSON). Errors: `file`, at `at` + the
/// offset in `bytes`, with what was expected there.
Result<NetworkMessage> decode(std::string_view bytes, std::uint8_t type,
                              const body::BodyDataBase* standard, const std::string& file = {},
                              std::size_t at = 0);
/// `m`'s fields as one JSON object, appended to `out`.
void append_json(const NetworkMessage& m, std::string& out);
/// The JSON object of the fields `bytes` encode for a message of type `type` (decoded on
/// `standard`, as `decode`), appended to `out`; false when they do not decode.
bool append_json(std::string_view bytes, std::uint8_t type, const body::BodyDataBase* standard,
                 std::string& out);
/// `m`'s fields one by one: each field's name and its value as JSON, in the codec's order (to
/// say which field of two messages differs).
std::vector<std::pair<std::string, std::string>> field_texts(const NetworkMessage& m);
/// The number of message types (NetworkMessage alternatives).
inline constexpr std::uint8_t kMessageTypes = std::variant_size_v<NetworkMessage>;
/// The type index named `name` (type_name's inverse); kMessageTypes when none is.
std::uint8_t type_index(std::string_view name);

}  // namespace labansim::messages
