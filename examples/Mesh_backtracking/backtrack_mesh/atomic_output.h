// The output files of backtrack_mesh: each is written to a temporary file in the folder of its
// final name and renamed to it at the end, so that a failure or an interruption never leaves a
// partial file under the final name. The temporary files not yet renamed are kept in a registry
// that the program's signal handler empties (`remove_temporary_files()`, async-signal-safe)
// before it exits.

#ifndef BACKTRACK_MESH_ATOMIC_OUTPUT_H
#define BACKTRACK_MESH_ATOMIC_OUTPUT_H

#include <CGAL/Mesh_backtracking/IO/medit.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/stat.h>
#include <unistd.h>
#define BACKTRACK_MESH_ATOMIC_OUTPUT_POSIX 1
#endif

namespace backtrack_mesh {

// An output file that cannot be created, written or renamed; `what()` is `FILE: problem`.
class Output_file_error : public std::runtime_error
{
public:
  Output_file_error(const std::string& path, const std::string& problem) : std::runtime_error(path + ": " + problem) {}
};

namespace detail {

// The temporary files being written, in fixed storage, so that a signal handler can remove them.
struct Temporary_file_registry
{
  static constexpr int capacity = 16;
  static constexpr std::size_t path_size = 4096;
  char paths[capacity][path_size];
  volatile std::sig_atomic_t used[capacity];
};

inline Temporary_file_registry& temporary_file_registry()
{
  static Temporary_file_registry r{};
  return r;
}

inline int register_temporary_file(const std::string& path)
{
  Temporary_file_registry& r = temporary_file_registry();
  if(path.size() >= Temporary_file_registry::path_size) return -1;
  for(int i = 0; i < Temporary_file_registry::capacity; ++i)
    if(!r.used[i]) {
      std::memcpy(r.paths[i], path.c_str(), path.size() + 1);
      r.used[i] = 1;
      return i;
    }
  return -1;
}

inline void unregister_temporary_file(int slot)
{
  if(slot >= 0) temporary_file_registry().used[slot] = 0;
}

} // namespace detail

// Removes the temporary files of the `Atomic_output_file` objects not yet committed. It only calls
// async-signal-safe functions, so a signal handler may call it before `_Exit()`.
inline void remove_temporary_files()
{
  detail::Temporary_file_registry& r = detail::temporary_file_registry();
  for(int i = 0; i < detail::Temporary_file_registry::capacity; ++i)
    if(r.used[i]) {
#ifdef BACKTRACK_MESH_ATOMIC_OUTPUT_POSIX
      ::unlink(r.paths[i]);
#else
      std::remove(r.paths[i]);
#endif
      r.used[i] = 0;
    }
}

// An output file written to a temporary file in the same folder and renamed to its name by
// `commit()`. The temporary file is removed by the destructor if `commit()` was not called (and by
// `remove_temporary_files()`).
class Atomic_output_file
{
public:
  // Creates the temporary file `DIR/.NAME.tmpXXXXXX.EXT`: the extension of `path` is kept at the
  // end, for programs that choose a format by extension (gnuplot).
  explicit Atomic_output_file(const std::string& path) : m_path(path)
  {
    namespace fs = std::filesystem;
    const fs::path p(path);
    if(p.filename().empty() || p.filename() == "." || p.filename() == "..")
      throw Output_file_error(path, "not a file name");
    std::error_code ec;
    if(fs::is_directory(p, ec)) throw Output_file_error(path, "cannot write: is a directory");
    const fs::path dir = p.parent_path();
    const std::string ext = p.extension().string();
    const std::string base = "." + p.filename().string() + ".tmp";
#ifdef BACKTRACK_MESH_ATOMIC_OUTPUT_POSIX
    std::string templ = (dir.empty() ? fs::path(base) : dir / base).string() + "XXXXXX" + ext;
    std::vector<char> buf(templ.begin(), templ.end());
    buf.push_back('\0');
    errno = 0;
    const int fd = ::mkstemps(buf.data(), static_cast<int>(ext.size()));
    if(fd < 0) {
      const int e = errno;
      throw Output_file_error(path, std::string("cannot create a temporary file: ") + std::strerror(e));
    }
    // mkstemps creates the file with mode 0600: give it the usual mode of a new file.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, static_cast<mode_t>(0666 & ~mask));
    ::close(fd);
    m_temporary.assign(buf.data());
#else
    for(int k = 0;; ++k) {
      const std::string name = (dir.empty() ? fs::path(base) : dir / base).string() + std::to_string(std::rand()) + ext;
      if(!fs::exists(name, ec)) { m_temporary = name; break; }
      if(k > 100) throw Output_file_error(path, "cannot create a temporary file");
    }
#endif
    m_slot = detail::register_temporary_file(m_temporary);
    m_stream.open(m_temporary, std::ios::binary | std::ios::trunc);
    if(!m_stream) {
      discard();
      throw Output_file_error(path, "cannot open a temporary file for writing");
    }
  }

  Atomic_output_file(const Atomic_output_file&) = delete;
  Atomic_output_file& operator=(const Atomic_output_file&) = delete;

  ~Atomic_output_file() { discard(); }

  // The stream to write to (the temporary file).
  std::ostream& stream() { return m_stream; }
  // The name of the temporary file, for a program that writes it itself (close `stream()` first
  // with `close_stream()`).
  const std::string& temporary_path() const { return m_temporary; }
  const std::string& path() const { return m_path; }

  // Closes the stream, checking that everything was written.
  void close_stream()
  {
    if(!m_stream.is_open()) return;
    m_stream.flush();
    const bool ok = static_cast<bool>(m_stream);
    m_stream.close();
    if(!ok || m_stream.fail()) {
      discard();
      throw Output_file_error(m_path, "write error (disk full?)");
    }
  }

  // Closes the temporary file and renames it to the final name.
  void commit()
  {
    close_stream();
    std::error_code ec;
    std::filesystem::rename(m_temporary, m_path, ec);
    if(ec) {
      discard();
      throw Output_file_error(m_path, "cannot rename the temporary file: " + ec.message());
    }
    detail::unregister_temporary_file(m_slot);
    m_slot = -1;
    m_temporary.clear();
  }

  // Removes the temporary file.
  void discard()
  {
    if(m_stream.is_open()) m_stream.close();
    if(!m_temporary.empty()) {
      std::error_code ec;
      std::filesystem::remove(m_temporary, ec);
      m_temporary.clear();
    }
    detail::unregister_temporary_file(m_slot);
    m_slot = -1;
  }

private:
  std::string m_path, m_temporary;
  std::ofstream m_stream;
  int m_slot = -1;
};

// Writes `mesh` to the temporary files of `files`, those of `mesh_output_files()` for the output
// path (one, or TetGen's .node, .ele and .face), and closes them; the caller commits them.
inline void write_mesh_files(std::vector<std::unique_ptr<Atomic_output_file>>& files,
                             const CGAL::Mesh_backtracking::IO::Medit_mesh& mesh,
                             const CGAL::Mesh_backtracking::IO::Mesh_write_options& options)
{
  if(files.size() == 3) CGAL::Mesh_backtracking::IO::write_tetgen(files[0]->stream(), files[1]->stream(), files[2]->stream(), mesh);
  else CGAL::Mesh_backtracking::IO::write_mesh(files[0]->stream(), files[0]->path(), mesh, options);
  for(auto& f : files) f->close_stream();
}

} // namespace backtrack_mesh

#endif // BACKTRACK_MESH_ATOMIC_OUTPUT_H
