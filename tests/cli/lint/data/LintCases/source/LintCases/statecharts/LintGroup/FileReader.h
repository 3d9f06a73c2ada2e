// User code of state FileReader: onEnter reads a file (SCC4004).
#pragma once

#include "FileReader.generated.h"

namespace LintGroup {

class FileReader : public FileReaderGeneratedBase<FileReader> {
public:
  void onEnter() override;
};

}  // namespace LintGroup
