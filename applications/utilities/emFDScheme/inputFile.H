/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
-------------------------------------------------------------------------------
Description
    A plain-text input file of `key value...` lines for the standalone
    finite-difference scheme (no OpenFOAM):

        # comment to the end of the line
        mu          0.13
        boxLength   2 1 1
        dragLaw     constant

    One key per line, its values separated by blanks; blank lines and
    everything after '#' are ignored. A key given twice is an error.

    Every getter checks what it reads and throws InputError naming the
    file, the line, the key, the value and what would be valid; a missing
    required key names the file, the key and its valid range. After all
    reads, checkAllUsed() rejects keys nobody read (a typo, or a key that
    the chosen settings do not use), listing them.

\*---------------------------------------------------------------------------*/

#ifndef emp_fd_inputFile_H
#define emp_fd_inputFile_H

#include <Eigen/Dense>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace emp
{
namespace fd
{

//- Bad or missing input
class InputError
:
    public std::runtime_error
{
public:

    explicit InputError(const std::string& msg)
    :
        std::runtime_error(msg)
    {}
};


//- An interval of valid values, each end open or closed
struct Range
{
    double lo;
    double hi;
    bool loOpen;
    bool hiOpen;

    bool contains(const double x) const;

    //- As "[0, 1]", "(0, inf)"
    std::string str() const;

    //- (0, inf)
    static Range positive();

    //- [0, inf)
    static Range nonNegative();

    //- [lo, hi]
    static Range closed(const double lo, const double hi);

    //- (-inf, inf)
    static Range any();
};


/*---------------------------------------------------------------------------*\
                          Class InputFile Declaration
\*---------------------------------------------------------------------------*/

class InputFile
{
    //- One key's values and where they were given
    struct Entry
    {
        std::vector<std::string> values;
        int line;
        mutable bool used;
    };

    //- The file's name, for the messages
    std::string name_;

    std::map<std::string, Entry> entries_;


    // Private member functions

        //- Parse the text of the file
        void parse(const std::string& text);

        //- The entry of a key that must be present
        const Entry& required(const std::string& key, const Range& r) const;

        //- The single value of an entry
        const std::string& single(const std::string& key, const Entry& e)
            const;

        //- Value number i of an entry as a number in r
        double number
        (
            const std::string& key,
            const Entry& e,
            const std::size_t i,
            const Range& r
        ) const;

        //- "file:line: key 'k'"
        std::string where(const std::string& key, const Entry& e) const;


public:

    // Constructors

        //- Read the named file; throws InputError if it cannot be read
        //  or a line is malformed
        explicit InputFile(const std::string& fileName);

        //- From the text of a file, named name in the messages
        InputFile(const std::string& text, const std::string& name);


    // Member functions

        const std::string& name() const
        {
            return name_;
        }

        bool found(const std::string& key) const;

        //- A required number in r
        double scalar(const std::string& key, const Range& r) const;

        //- An optional number in r, deflt if absent
        double scalar
        (
            const std::string& key,
            const Range& r,
            const double deflt
        ) const;

        //- A required integer in [lo, hi]
        int integer(const std::string& key, const int lo, const int hi)
            const;

        //- An optional integer in [lo, hi], deflt if absent
        int integer
        (
            const std::string& key,
            const int lo,
            const int hi,
            const int deflt
        ) const;

        //- A required list of n numbers, each in r
        std::vector<double> numbers
        (
            const std::string& key,
            const std::size_t n,
            const Range& r
        ) const;

        //- A required 3-vector, each component in r
        Eigen::Vector3d vector
        (
            const std::string& key,
            const Range& r = Range::any()
        ) const;

        //- A required word, one of valid
        std::string word
        (
            const std::string& key,
            const std::vector<std::string>& valid
        ) const;

        //- An optional word, one of valid, deflt if absent
        std::string word
        (
            const std::string& key,
            const std::vector<std::string>& valid,
            const std::string& deflt
        ) const;

        //- Throw InputError: message about the given key (at its line if
        //  present)
        [[noreturn]] void fail
        (
            const std::string& key,
            const std::string& message
        ) const;

        //- Throw InputError listing the keys no getter read
        void checkAllUsed() const;
};

} // End namespace fd
} // End namespace emp

#endif

// ************************************************************************* //
