#include "exporters/spooled_file.hpp"

#include <fstream>

namespace labansim::exporters {

SpooledFile::SpooledFile(const std::filesystem::path& target)
    : file_(target), spool_(std::filesystem::path(target) += ".spool") {}

bool SpooledFile::finish(const std::function<void(std::ostream& out)>& head) {
  spool_.stream().flush();
  if (!spool_.stream()) return false;
  std::ifstream in(spool_.temporary(), std::ios::binary);
  if (!in) return false;
  head(file_.stream());
  // An empty spool: nothing to copy (inserting an empty streambuf would fail the output).
  if (in.peek() != std::char_traits<char>::eof()) file_.stream() << in.rdbuf();
  return !in.bad();
}

}  // namespace labansim::exporters
