#include "exporters/spooled_file.hpp"

#include <fstream>

namespace labansim::exporters {

SpooledFile::SpooledFile(const std::filesystem::path& target)
    : file_(target), spool_(std::filesystem::path(target) += ".spool") {}

bool SpooledFile::finish(const std::function<void(std::ostream& out, std::istream& spool)>& head) {
  spool_.stream().flush();
  if (!spool_.stream()) return false;
  std::ifstream in(spool_.temporary(), std::ios::binary);
  if (!in) return false;
  head(file_.stream(), in);
  return !in.bad();
}

void copy_stream(std::istream& in, std::ostream& out) {
  if (in.peek() == std::char_traits<char>::eof()) return;
  out << in.rdbuf();
}

}  // namespace labansim::exporters
