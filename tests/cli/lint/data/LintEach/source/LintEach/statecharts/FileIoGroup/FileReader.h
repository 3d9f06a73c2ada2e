// User code of state FileReader: reads and writes files in onEnter and onExit (SCC4004).
#pragma once

#include "FileReader.generated.h"

namespace FileIoGroup {

class FileReader : public FileReaderGeneratedBase<FileReader> {
 public:
  void onEnter() override;
  void onExit() override;
};

}  // namespace FileIoGroup
