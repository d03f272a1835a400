#pragma once
// A folder of frames sent as one upload: packed into a tar (uncompressed: the frames are PNG
// and JPEG already) whose entries are relative to the folder, as the server's reader expects.
#include <string>

namespace mimic::cli {

// Writes `folder`'s regular files into a new tar at `tar_path`; refuses a folder with none.
// Symbolic links and other special files are left out (the server refuses them in archives).
void pack_folder_as_tar(const std::string& folder, const std::string& tar_path);

}  // namespace mimic::cli
