/*
 * pcl_frontier: exploration frontiers on sparse point-cloud maps.
 * SPDX-License-Identifier: BSD-3-Clause
 */
/** \file cli_test_helpers.h
 *  \brief Running a command-line tool from a test: a scratch folder, the exit code and what it
 *  printed.
 */
#pragma once

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <sys/wait.h>

namespace pcl_frontier_test
{
  /** A fresh folder under the system's temporary folder, removed at the end of the test. */
  class ScratchFolder
  {
    public:
      ScratchFolder ()
      {
        std::string pattern =
          (std::filesystem::temp_directory_path () / "pcl_frontier_XXXXXX").string ();
        path_ = ::mkdtemp (pattern.data ()) ? pattern : std::string ();
      }
      ~ScratchFolder ()
      {
        std::error_code ignored;
        std::filesystem::remove_all (path_, ignored);
      }
      std::string
      operator/ (const std::string& name) const
      {
        return (path_ + "/" + name);
      }
      const std::string&
      path () const
      {
        return (path_);
      }
      /** Number of entries in the folder. */
      std::size_t
      entries () const
      {
        std::size_t n = 0;
        for (const auto& e : std::filesystem::directory_iterator (path_))
          n += e.path ().empty () ? 0 : 1;
        return (n);
      }

    private:
      std::string path_;
  };

  /** What a command did. */
  struct CommandResult
  {
      int exit_code = -1;
      std::string output; ///< stdout and stderr together
  };

  /** Run a shell command line, capturing stdout and stderr. */
  inline CommandResult
  run (const std::string& command)
  {
    CommandResult result;
    FILE* pipe = ::popen ((command + " 2>&1").c_str (), "r");
    if (!pipe)
      return (result);
    std::array<char, 4096> buffer;
    std::size_t n;
    while ((n = std::fread (buffer.data (), 1, buffer.size (), pipe)) > 0)
      result.output.append (buffer.data (), n);
    const int status = ::pclose (pipe);
    result.exit_code = WIFEXITED (status) ? WEXITSTATUS (status) : -1;
    return (result);
  }

  /** Lines of \a text that are not empty. */
  inline std::size_t
  lineCount (const std::string& text)
  {
    std::size_t lines = 0;
    bool in_line = false;
    for (const char c : text)
    {
      if (c == '\n')
      {
        lines += in_line;
        in_line = false;
      }
      else
        in_line = true;
    }
    return (lines + in_line);
  }
} // namespace pcl_frontier_test
