#pragma once
// A key given twice in one JSON object: the parser keeps the last silently,
// so {"restitution": 0.9, ..., "restitution": 0.5} runs with 0.5 and no one
// sees it. Scenes refuse it, naming the key's JSON pointer.
#include <string>

namespace granular {

// Throws InputError "<origin>: <pointer>: given twice; ..." for the first
// duplicate key in `text`. Malformed text is left to the parser's own message.
void refuse_duplicate_keys(const std::string& text, const std::string& origin);

}  // namespace granular
