// Numbers as the commands' tables print them.
#pragma once

#include <string>

namespace vtol::cli {

// `value` with `decimals` places, a '+' before a positive one when `plus_sign` (the
// signed columns of table4: "+0.40"). A value that rounds to zero prints as "0.00", with no
// sign: "-0.00" reads as a small negative error, of a sign the table cannot show (TR-64's
// own "0" of runs 10, 13, 14). Not finite: as fmt prints it ("nan", "inf").
std::string FixedText(double value, int decimals, bool plus_sign = false);

}  // namespace vtol::cli
