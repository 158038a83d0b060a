// An output folder a tool owns: built beside its target and swapped in
// whole, so a failure leaves nothing half-written and an earlier result
// survives it, and replacing only what the tool itself wrote.
//
// Ownership is recorded, not guessed: every result folder holds a manifest
// (.granseg-output) naming the tool and the files it wrote. A later run
// replaces the folder only when everything in it is listed there; a folder
// holding anything else (a user's file, a subfolder, a link, a file of an
// earlier release that wrote no manifest), or holding one of the run's
// inputs, is refused with one line and nothing is touched. An empty folder
// is filled, keeping the folder itself. A symbolic link to a folder is
// followed (the link stays a link). Staging folders DIR.tmp-PID-N left by a
// process that died are removed at the next run into DIR, when their
// manifest shows they are staging folders (every file in one was written
// by the tool).
//
// python/granseg/outdir.py implements the same protocol for the Python
// tools; the manifest format is shared (see manifestText()).
#ifndef R1D_STAGED_OUTPUT_HPP
#define R1D_STAGED_OUTPUT_HPP

#include <string>
#include <utility>
#include <vector>

namespace r1d
{

// An input file of the run and the flag that named it ("--psd", "--data").
struct RunInput
{
    std::string flag;
    std::string path;
};

class StagedOutput
{
public:
    // dir: the target folder; flag: the option that named it (for errors);
    // tool: the program's name (recorded in the manifest; a folder of
    // another tool is refused); inputs: files the run reads, none of which
    // may lie inside dir. Throws seg::InputError naming flag and dir.
    StagedOutput(const std::string& dir, const std::string& flag, const std::string& tool,
                 const std::vector<RunInput>& inputs);
    ~StagedOutput();
    StagedOutput(const StagedOutput&) = delete;
    StagedOutput& operator=(const StagedOutput&) = delete;

    // the staging folder (figures are drawn into it before commit)
    const std::string& path() const { return staging_; }
    // the target as the user named it (for messages)
    const std::string& target() const { return named_; }
    void write(const std::string& name, const std::string& content);
    // Lists every file of the staging folder in its manifest and moves the
    // result into place (atomic exchange with an earlier result).
    void commit();
    // Notes for the user (stale staging folders removed or left), one a line.
    const std::vector<std::string>& notes() const { return notes_; }

    static const char* manifestName();

private:
    std::string named_, dir_, flag_, tool_, staging_;
    bool committed_, fillEmpty_;
    std::vector<std::string> notes_;
};

// The manifest's text: its format line, the tool, the state ("staging" or
// "result") and one "file NAME" line per file.
std::string manifestText(const std::string& tool, const std::string& state,
                         const std::vector<std::string>& files);

} // namespace r1d

#endif
