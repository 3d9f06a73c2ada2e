#pragma once
// The profiles file of the --into package (data/<Package>/StatechartProfiles-<Package>.xml,
// scc-format(5), "Profiles"): the clones keep their originals' per-profile defaults and
// Configurations, so every profile they name must be defined where the clones will be used,
// not only in the originals' package. Profiles that scc ships (SccUtility's) or that the
// target package defines already need nothing; the others are added with their parents.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scc/clone/GroupCloner.h"

namespace scc::clone {

struct ProfilesUpdate {
  std::filesystem::path file;
  bool exists = false;             // the file is there: it is updated, else created
  std::string oldContents;         // when it exists, the text it was checked against
  std::string contents;            // the new text
  std::vector<std::string> added;  // the profiles it gets, each after its parent
};

// Nullopt when the target needs no profile (or a problem was reported: an existing file that
// scc cannot rewrite without losing what it holds, or a profile it defines under another
// parent; errors name the file and say what to add).
std::optional<ProfilesUpdate> planProfiles(const resolve::Workspace& ws,
                                           const std::vector<ClonedGroup>& clones,
                                           const std::filesystem::path& intoPackage,
                                           const std::vector<std::filesystem::path>& shippedRoots,
                                           SourceManager& sources, DiagnosticEngine& diags);

// "  profiles FILE: create|update, adds A, B\n".
std::string profilesPlanText(const ProfilesUpdate& update);

// Creates the file (never replacing one that appeared meanwhile) or replaces it with the
// update, if its text is still the one planned on. True if written.
bool writeProfilesFile(const ProfilesUpdate& update, SourceManager& sources,
                       DiagnosticEngine& diags);

}  // namespace scc::clone
