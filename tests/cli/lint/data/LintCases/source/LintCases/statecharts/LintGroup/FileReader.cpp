#include "FileReader.h"

#include <fstream>

namespace LintGroup {

void FileReader::onEnter() {
  std::ifstream file("/etc/hostname");
  out.setresult(file.good() ? 1 : 0);
  emit<Done>();
}

}  // namespace LintGroup
