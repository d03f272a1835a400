#include "client/pack_folder.hpp"

#include <archive.h>
#include <archive_entry.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "core/error.hpp"

namespace mimic::cli {
namespace fs = std::filesystem;

void pack_folder_as_tar(const std::string& folder, const std::string& tar_path) {
  std::unique_ptr<archive, decltype(&archive_write_free)> a(archive_write_new(), archive_write_free);
  archive_write_set_format_pax_restricted(a.get());
  if (archive_write_open_filename(a.get(), tar_path.c_str()) != ARCHIVE_OK)
    throw InputError("file", "cannot write a temporary archive at " + tar_path);
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.is_regular_file() && !entry.is_symlink()) files.push_back(entry.path());
  if (files.empty()) throw InputError("file", folder + " has no files: not a recording");
  std::sort(files.begin(), files.end());  // the same folder packs to the same bytes
  std::vector<char> buffer(1 << 16);
  for (const fs::path& file : files) {
    const std::string name = fs::relative(file, folder).generic_string();
    std::unique_ptr<archive_entry, decltype(&archive_entry_free)> e(archive_entry_new(), archive_entry_free);
    archive_entry_set_pathname(e.get(), name.c_str());
    archive_entry_set_size(e.get(), static_cast<la_int64_t>(fs::file_size(file)));
    archive_entry_set_filetype(e.get(), AE_IFREG);
    archive_entry_set_perm(e.get(), 0644);
    if (archive_write_header(a.get(), e.get()) != ARCHIVE_OK)
      throw InputError("file", "cannot pack " + name + ": " + archive_error_string(a.get()));
    std::ifstream in(file, std::ios::binary);
    while (in) {
      in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      const auto n = in.gcount();
      if (n > 0 && archive_write_data(a.get(), buffer.data(), static_cast<std::size_t>(n)) < 0)
        throw InputError("file", "cannot pack " + name + ": " + archive_error_string(a.get()));
    }
  }
  if (archive_write_close(a.get()) != ARCHIVE_OK) throw InputError("file", "cannot finish the temporary archive " + tar_path);
}

}  // namespace mimic::cli
