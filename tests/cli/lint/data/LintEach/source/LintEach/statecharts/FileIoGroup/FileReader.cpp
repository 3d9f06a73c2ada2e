#include "FileReader.h"

#include <cstdio>
#include <fstream>

namespace FileIoGroup {

void FileReader::onEnter() {
  std::ifstream file("/etc/hostname");
  out.setresult(file.good() ? 1 : 0);
  emit<Done>();
}

void FileReader::onExit() {
  std::ofstream log("/tmp/FileReader.log");
  log << "left\n";
  if (std::FILE* f = std::fopen("/etc/hostname", "r")) std::fclose(f);
}

}  // namespace FileIoGroup
