#include "r1d/stagedOutput.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include "seg/errors.hpp"

namespace r1d
{

namespace
{

const char* const manifestFile = ".granseg-output";
const char* const manifestFormat = "granseg-output-manifest 1";

std::string withoutTrailingSlash(const std::string& path)
{
    std::string p = path;
    while (p.size() > 1 && p[p.size() - 1] == '/')
    {
        p.erase(p.size() - 1);
    }
    return p;
}

std::string parentOf(const std::string& p)
{
    const std::size_t slash = p.rfind('/');
    if (slash == std::string::npos)
    {
        return ".";
    }
    return slash == 0 ? "/" : p.substr(0, slash);
}

std::string baseName(const std::string& p)
{
    const std::size_t slash = p.rfind('/');
    return slash == std::string::npos ? p : p.substr(slash + 1);
}

bool lstatOk(const std::string& path, struct stat& st)
{
    return ::lstat(path.c_str(), &st) == 0;
}

bool isDirectory(const std::string& path)
{
    struct stat st;
    return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

bool isRegularFile(const std::string& path)
{
    struct stat st;
    return lstatOk(path, st) && S_ISREG(st.st_mode);
}

bool exists(const std::string& path)
{
    struct stat st;
    return lstatOk(path, st);
}

std::string realPath(const std::string& path)
{
    char* r = ::realpath(path.c_str(), nullptr);
    if (!r)
    {
        return std::string();
    }
    const std::string s(r);
    std::free(r);
    return s;
}

std::vector<std::string> entries(const std::string& dir)
{
    std::vector<std::string> names;
    DIR* d = ::opendir(dir.c_str());
    if (!d)
    {
        return names;
    }
    while (const dirent* e = ::readdir(d))
    {
        const std::string n = e->d_name;
        if (n != "." && n != "..")
        {
            names.push_back(n);
        }
    }
    ::closedir(d);
    return names;
}

struct Manifest
{
    bool present = false;
    bool valid = false;
    std::string tool, state;
    std::vector<std::string> files;

    bool lists(const std::string& name) const
    {
        for (const std::string& f : files)
        {
            if (f == name)
            {
                return true;
            }
        }
        return false;
    }
};

Manifest readManifest(const std::string& dir)
{
    Manifest m;
    const std::string path = dir + "/" + manifestFile;
    if (!isRegularFile(path))
    {
        m.present = exists(path);
        return m;
    }
    m.present = true;
    std::ifstream in(path.c_str());
    std::string line;
    if (!std::getline(in, line) || line != manifestFormat)
    {
        return m;
    }
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#')
        {
            continue;
        }
        const std::size_t space = line.find(' ');
        const std::string key = line.substr(0, space);
        const std::string value = space == std::string::npos ? std::string() : line.substr(space + 1);
        if (key == "tool")
        {
            m.tool = value;
        }
        else if (key == "state")
        {
            m.state = value;
        }
        else if (key == "file" && !value.empty() && value.find('/') == std::string::npos)
        {
            m.files.push_back(value);
        }
    }
    m.valid = !m.tool.empty() && (m.state == "staging" || m.state == "result");
    return m;
}

void writeTextFile(const std::string& path, const std::string& text)
{
    const std::string tmp = path + ".new";
    {
        std::ofstream f(tmp.c_str());
        f << text;
        f.close();
        if (!f)
        {
            ::unlink(tmp.c_str());
            throw seg::InputError("writing " + path + " failed (" + std::strerror(errno) + ")");
        }
    }
    if (::rename(tmp.c_str(), path.c_str()) != 0)
    {
        const std::string why = std::strerror(errno);
        ::unlink(tmp.c_str());
        throw seg::InputError("writing " + path + " failed (" + why + ")");
    }
}

// Removes what a manifest shows the tool wrote: every regular file of a
// staging folder, the listed files of a result; then the manifest and the
// folder. Returns "" or a note on what was left and why.
std::string removeOwned(const std::string& dir, const Manifest& m)
{
    for (const std::string& n : entries(dir))
    {
        const std::string e = dir + "/" + n;
        const bool ours = m.state == "staging" || m.lists(n);
        if (n != manifestFile && ours && isRegularFile(e))
        {
            ::unlink(e.c_str());
        }
    }
    ::unlink((dir + "/" + manifestFile).c_str());
    if (::rmdir(dir.c_str()) != 0)
    {
        return "left " + dir + ": it holds files " + m.tool + " did not write";
    }
    return std::string();
}

// "<base>.tmp-<pid>-..." -> pid (0: not a staging name of base).
long stagingPid(const std::string& entry, const std::string& base)
{
    const std::string head = base + ".tmp-";
    if (entry.compare(0, head.size(), head) != 0)
    {
        return 0;
    }
    const char* digits = entry.c_str() + head.size();
    char* end = nullptr;
    const long pid = std::strtol(digits, &end, 10);
    if (end == digits || pid <= 0 || (*end != '\0' && *end != '-'))
    {
        return 0;
    }
    return pid;
}

bool processAlive(long pid)
{
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

std::string listed(const std::vector<std::string>& names)
{
    std::string s;
    for (std::size_t k = 0; k < names.size() && k < 3; ++k)
    {
        s += (k ? ", " : "") + names[k];
    }
    if (names.size() > 3)
    {
        std::ostringstream os;
        os << " and " << names.size() - 3 << " more";
        s += os.str();
    }
    return s;
}

} // namespace

const char* StagedOutput::manifestName()
{
    return manifestFile;
}

std::string manifestText(const std::string& tool, const std::string& state,
                         const std::vector<std::string>& files)
{
    std::ostringstream os;
    os << manifestFormat << '\n'
       << "# Written by " << tool << ". Its next run with this folder as its output replaces the\n"
       << "# files listed here and nothing else; a folder holding other files is refused.\n"
       << "tool " << tool << '\n'
       << "state " << state << '\n';
    for (const std::string& f : files)
    {
        os << "file " << f << '\n';
    }
    return os.str();
}

StagedOutput::StagedOutput(const std::string& dir, const std::string& flag, const std::string& tool,
                           const std::vector<RunInput>& inputs)
    : named_(withoutTrailingSlash(dir)), flag_(flag), tool_(tool), committed_(false), fillEmpty_(false)
{
    const std::string what = flag + " " + named_ + ": ";
    if (named_.empty())
    {
        throw seg::InputError(flag + ": empty folder name, expected a folder");
    }
    struct stat st;
    dir_ = named_;
    if (lstatOk(named_, st) && S_ISLNK(st.st_mode))
    {
        // followed, never replaced: the result goes where the link points
        dir_ = realPath(named_);
        if (dir_.empty() || !isDirectory(dir_))
        {
            throw seg::InputError(what + "a symbolic link to " + (dir_.empty() ? "a missing path" : dir_)
                                  + ", expected a folder or a link to one");
        }
    }
    if (exists(dir_) && !isDirectory(dir_))
    {
        throw seg::InputError(what + "exists and is not a folder, expected a folder path");
    }
    const std::string parent = parentOf(dir_);
    if (!isDirectory(parent))
    {
        throw seg::InputError(what + "parent folder " + parent + " does not exist");
    }
    // none of the run's inputs may be inside (they would be replaced)
    const std::string realDir = isDirectory(dir_) ? realPath(dir_) : std::string();
    if (!realDir.empty())
    {
        for (const RunInput& in : inputs)
        {
            const std::string r = in.path.empty() ? std::string() : realPath(in.path);
            if (!r.empty() && r.compare(0, realDir.size() + 1, realDir + "/") == 0)
            {
                throw seg::InputError(what + "holds this run's input " + in.path + " (" + in.flag
                                      + "), expected an output folder apart from the inputs "
                                        "(nothing written)");
            }
        }
    }
    if (isDirectory(dir_))
    {
        const std::vector<std::string> names = entries(dir_);
        const Manifest m = readManifest(dir_);
        std::vector<std::string> foreign;
        for (const std::string& n : names)
        {
            if (n == manifestFile)
            {
                continue;
            }
            const std::string e = named_ + "/" + n;
            if (m.valid && m.lists(n) && !isRegularFile(dir_ + "/" + n))
            {
                throw seg::InputError(what + e + (isDirectory(dir_ + "/" + n) ? " is a folder" : " is not a regular file")
                                      + ", expected the file " + tool + " wrote there (nothing replaced)");
            }
            if (!(m.valid && m.lists(n)))
            {
                foreign.push_back(n);
            }
        }
        if (!names.empty() && m.valid && m.tool != tool)
        {
            throw seg::InputError(what + "holds a result of " + m.tool + ", expected an empty folder, a new one or "
                                  "an earlier " + tool + " result (nothing replaced)");
        }
        if (!foreign.empty())
        {
            throw seg::InputError(what + "holds " + listed(foreign) + ", which " + tool + " did not write"
                                  + (m.valid ? "" : " (no .granseg-output manifest)")
                                  + ", expected an empty folder, a new one or an earlier " + tool
                                  + " result (nothing replaced)");
        }
        if (names.empty())
        {
            fillEmpty_ = true;
        }
        else if (!m.valid)
        {
            throw seg::InputError(what + "its .granseg-output manifest is unreadable, expected an empty folder, "
                                  "a new one or an earlier " + tool + " result (nothing replaced)");
        }
    }
    // staging folders of runs into this target that died
    const std::string base = baseName(dir_);
    for (const std::string& n : entries(parent))
    {
        const long pid = stagingPid(n, base);
        const std::string e = parent + "/" + n;
        if (pid == 0 || pid == static_cast<long>(::getpid()) || processAlive(pid) || !lstatOk(e, st)
            || !S_ISDIR(st.st_mode))
        {
            continue;
        }
        const Manifest m = readManifest(e);
        if (!m.valid || m.tool != tool)
        {
            notes_.push_back("left " + e + ": a folder of a process that ended, with no " + tool
                             + " staging manifest (not removed)");
            continue;
        }
        const std::string left = removeOwned(e, m);
        notes_.push_back(left.empty() ? "removed " + e + ", the staging folder of a run that died" : left);
    }
    static int sequence = 0;
    std::ostringstream tmpName;
    tmpName << dir_ << ".tmp-" << ::getpid() << "-" << ++sequence;
    staging_ = tmpName.str();
    if (::mkdir(staging_.c_str(), 0755) != 0)
    {
        throw seg::InputError(what + "cannot create " + staging_ + " (" + std::strerror(errno) + ")");
    }
    writeTextFile(staging_ + "/" + manifestFile, manifestText(tool_, "staging", {}));
}

StagedOutput::~StagedOutput()
{
    if (!committed_)
    {
        Manifest m;
        m.tool = tool_;
        m.state = "staging";
        removeOwned(staging_, m);
    }
}

void StagedOutput::write(const std::string& name, const std::string& content)
{
    if (name.empty() || name.find('/') != std::string::npos || name == manifestFile)
    {
        throw seg::InputError(flag_ + " " + named_ + ": '" + name + "' is no file name of a result");
    }
    std::ofstream f((staging_ + "/" + name).c_str());
    f << content;
    f.close();
    if (!f)
    {
        throw seg::InputError(flag_ + " " + named_ + ": writing " + name + " failed (" + std::strerror(errno) + ")");
    }
}

void StagedOutput::commit()
{
    const std::string what = flag_ + " " + named_ + ": ";
    std::vector<std::string> files;
    for (const std::string& n : entries(staging_))
    {
        if (n != manifestFile && isRegularFile(staging_ + "/" + n))
        {
            files.push_back(n);
        }
    }
    writeTextFile(staging_ + "/" + manifestFile, manifestText(tool_, "result", files));
    if (!exists(dir_))
    {
        if (::rename(staging_.c_str(), dir_.c_str()) != 0)
        {
            throw seg::InputError(what + "moving the result into place failed (" + std::strerror(errno) + ")");
        }
        committed_ = true;
        return;
    }
    if (fillEmpty_)
    {
        // the user's empty folder is kept: the files move into it, the
        // manifest last (a failure takes back what was moved)
        if (!entries(dir_).empty())
        {
            throw seg::InputError(what + "is no longer empty, expected the empty folder checked at the start "
                                  "(nothing written)");
        }
        files.push_back(manifestFile);
        for (std::size_t k = 0; k < files.size(); ++k)
        {
            const std::string from = staging_ + "/" + files[k], to = dir_ + "/" + files[k];
            if (::rename(from.c_str(), to.c_str()) != 0)
            {
                const std::string why = std::strerror(errno);
                for (std::size_t j = 0; j < k; ++j)
                {
                    ::rename((dir_ + "/" + files[j]).c_str(), (staging_ + "/" + files[j]).c_str());
                }
                throw seg::InputError(what + "moving the result into place failed (" + why + "), nothing written");
            }
        }
        committed_ = true;
        ::rmdir(staging_.c_str());
        return;
    }
    // One atomic exchange of the new and the old folder (Linux renameat2);
    // where the file system lacks it, two renames (the old result is moved
    // aside first, so one of them is always complete).
    std::string old = staging_;
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) != 0)
    {
        old = staging_ + "-old";
        if (::rename(dir_.c_str(), old.c_str()) != 0 || ::rename(staging_.c_str(), dir_.c_str()) != 0)
        {
            const std::string why = std::strerror(errno);
            ::rename(old.c_str(), dir_.c_str());
            throw seg::InputError(what + "replacing the earlier result failed (" + why + "), nothing replaced");
        }
    }
    committed_ = true;
    const std::string left = removeOwned(old, readManifest(old));
    if (!left.empty())
    {
        notes_.push_back(left);
    }
}

} // namespace r1d
