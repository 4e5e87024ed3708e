// Errors in user input (case files, STL files, dictionary entries).
// The message always names the file, the entry and the allowed range, so the
// OpenFOAM-side driver can forward it as a FatalIOError.
#pragma once

#include <stdexcept>
#include <string>

namespace dem
{

class InputError : public std::runtime_error
{
public:
    InputError(const std::string& file, const std::string& entry,
               const std::string& what)
    :
        std::runtime_error(file + ": entry '" + entry + "': " + what),
        file_(file),
        entry_(entry)
    {}

    const std::string& file() const { return file_; }
    const std::string& entry() const { return entry_; }

private:
    std::string file_;
    std::string entry_;
};

} // namespace dem
