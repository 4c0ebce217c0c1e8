#pragma once
// The one file browser of the lab: a folder's entries, folders first, files filtered by extension. The volume's Open,
// File > Open, sessions, shaders and recordings all use it.
#include <string>
#include <vector>

namespace vislab::app {

// Draws the folder field and its entries (hidden ones, whose names start with a dot, left out); true when a file was
// picked (its path in `chosen`). `extensions`: the lower-case endings shown (".nii.gz" counts as one), all files where
// it is empty.
bool fileBrowser(std::string& folder, std::string& chosen, const std::vector<std::string>& extensions);
// A "Browse..." button and its popup around fileBrowser, starting in path's folder (else `folder`, else the working
// directory); sets path to the picked file and returns true then.
bool browseButton(const char* id, std::string& path, std::string& folder, const std::vector<std::string>& extensions);

}  // namespace vislab::app
