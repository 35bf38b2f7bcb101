/*---------------------------------------------------------------------------*\
    emParticleFoam: charged and magnetizable particles in a flowing fluid
    Copyright (C) 2026 emParticleFoam authors
    License: GPL-3.0-or-later (see README.md); built on OpenFOAM v1912.
\*---------------------------------------------------------------------------*/

#include "inputFile.H"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace emp
{
namespace fd
{

// * * * * * * * * * * * * * * * * * Range  * * * * * * * * * * * * * * * * //

bool Range::contains(const double x) const
{
    const bool aboveLo = loOpen ? x > lo : x >= lo;
    const bool belowHi = hiOpen ? x < hi : x <= hi;
    return aboveLo && belowHi;
}


std::string Range::str() const
{
    std::ostringstream os;
    os << (loOpen ? "(" : "[");
    if (std::isinf(lo)) { os << "-inf"; } else { os << lo; }
    os << ", ";
    if (std::isinf(hi)) { os << "inf"; } else { os << hi; }
    os << (hiOpen ? ")" : "]");
    return os.str();
}


Range Range::positive()
{
    return {0, HUGE_VAL, true, true};
}


Range Range::nonNegative()
{
    return {0, HUGE_VAL, false, true};
}


Range Range::closed(const double lo, const double hi)
{
    return {lo, hi, false, false};
}


Range Range::any()
{
    return {-HUGE_VAL, HUGE_VAL, true, true};
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

InputFile::InputFile(const std::string& fileName)
:
    name_(fileName)
{
    std::ifstream is(fileName);
    if (!is)
    {
        throw InputError("Cannot open input file '" + fileName + "'");
    }
    std::ostringstream text;
    text << is.rdbuf();
    parse(text.str());
}


InputFile::InputFile(const std::string& text, const std::string& name)
:
    name_(name)
{
    parse(text);
}


// * * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * //

void InputFile::parse(const std::string& text)
{
    std::istringstream is(text);
    std::string line;
    for (int lineNo = 1; std::getline(is, line); ++lineNo)
    {
        std::istringstream words(line.substr(0, line.find('#')));
        std::string key;
        if (!(words >> key))
        {
            continue;
        }
        Entry e{{}, lineNo, false};
        for (std::string w; words >> w; )
        {
            e.values.push_back(w);
        }
        if (e.values.empty())
        {
            std::ostringstream msg;
            msg << name_ << ":" << lineNo << ": key '" << key
                << "' has no value";
            throw InputError(msg.str());
        }
        const auto previous = entries_.find(key);
        if (previous != entries_.end())
        {
            std::ostringstream msg;
            msg << name_ << ":" << lineNo << ": key '" << key
                << "' given twice (first on line " << previous->second.line
                << ")";
            throw InputError(msg.str());
        }
        entries_.emplace(key, e);
    }
}


std::string InputFile::where(const std::string& key, const Entry& e) const
{
    std::ostringstream os;
    os << name_ << ":" << e.line << ": key '" << key << "'";
    return os.str();
}


const InputFile::Entry& InputFile::required
(
    const std::string& key,
    const Range& r
) const
{
    const auto it = entries_.find(key);
    if (it == entries_.end())
    {
        throw InputError
        (
            name_ + ": missing key '" + key + "' (valid range "
          + r.str() + ")"
        );
    }
    it->second.used = true;
    return it->second;
}


const std::string& InputFile::single
(
    const std::string& key,
    const Entry& e
) const
{
    if (e.values.size() != 1)
    {
        std::ostringstream msg;
        msg << where(key, e) << ": expected one value, found "
            << e.values.size();
        throw InputError(msg.str());
    }
    return e.values[0];
}


double InputFile::number
(
    const std::string& key,
    const Entry& e,
    const std::size_t i,
    const Range& r
) const
{
    const std::string& s = e.values[i];
    char* end = nullptr;
    errno = 0;
    const double x = std::strtod(s.c_str(), &end);
    if
    (
        end == s.c_str() || *end != '\0' || errno == ERANGE
     || !std::isfinite(x)
    )
    {
        throw InputError
        (
            where(key, e) + ": '" + s + "' is not a finite number (valid "
            "range " + r.str() + ")"
        );
    }
    if (!r.contains(x))
    {
        std::ostringstream msg;
        msg << where(key, e) << ": value " << s
            << " is outside the valid range " << r.str();
        throw InputError(msg.str());
    }
    return x;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool InputFile::found(const std::string& key) const
{
    return entries_.count(key) > 0;
}


double InputFile::scalar(const std::string& key, const Range& r) const
{
    const Entry& e = required(key, r);
    single(key, e);
    return number(key, e, 0, r);
}


double InputFile::scalar
(
    const std::string& key,
    const Range& r,
    const double deflt
) const
{
    return found(key) ? scalar(key, r) : deflt;
}


int InputFile::integer(const std::string& key, const int lo, const int hi)
    const
{
    const Range r = Range::closed(lo, hi);
    const Entry& e = required(key, r);
    const double x = number(key, e, 0, r);
    single(key, e);
    if (x != std::floor(x))
    {
        throw InputError
        (
            where(key, e) + ": '" + e.values[0] + "' is not an integer "
            "(valid range " + r.str() + ")"
        );
    }
    return static_cast<int>(x);
}


int InputFile::integer
(
    const std::string& key,
    const int lo,
    const int hi,
    const int deflt
) const
{
    return found(key) ? integer(key, lo, hi) : deflt;
}


std::vector<double> InputFile::numbers
(
    const std::string& key,
    const std::size_t n,
    const Range& r
) const
{
    const Entry& e = required(key, r);
    if (e.values.size() != n)
    {
        std::ostringstream msg;
        msg << where(key, e) << ": expected " << n << " numbers, found "
            << e.values.size() << " (each in " << r.str() << ")";
        throw InputError(msg.str());
    }
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        x[i] = number(key, e, i, r);
    }
    return x;
}


Eigen::Vector3d InputFile::vector(const std::string& key, const Range& r)
    const
{
    const std::vector<double> x = numbers(key, 3, r);
    return Eigen::Vector3d(x[0], x[1], x[2]);
}


std::string InputFile::word
(
    const std::string& key,
    const std::vector<std::string>& valid
) const
{
    std::string list;
    for (const std::string& w : valid)
    {
        list += " " + w;
    }

    const auto it = entries_.find(key);
    if (it == entries_.end())
    {
        throw InputError
        (
            name_ + ": missing key '" + key + "' (valid:" + list + ")"
        );
    }
    it->second.used = true;
    const std::string& w = single(key, it->second);
    for (const std::string& v : valid)
    {
        if (w == v)
        {
            return w;
        }
    }
    throw InputError
    (
        where(key, it->second) + ": '" + w + "' is not valid (valid:" + list
      + ")"
    );
}


std::string InputFile::word
(
    const std::string& key,
    const std::vector<std::string>& valid,
    const std::string& deflt
) const
{
    return found(key) ? word(key, valid) : deflt;
}


void InputFile::fail(const std::string& key, const std::string& message)
    const
{
    const auto it = entries_.find(key);
    if (it == entries_.end())
    {
        throw InputError(name_ + ": key '" + key + "': " + message);
    }
    throw InputError(where(key, it->second) + ": " + message);
}


void InputFile::checkAllUsed() const
{
    std::string unused;
    for (const auto& entry : entries_)
    {
        if (!entry.second.used)
        {
            std::ostringstream os;
            os << (unused.empty() ? "" : ", ") << "'" << entry.first
               << "' (line " << entry.second.line << ")";
            unused += os.str();
        }
    }
    if (!unused.empty())
    {
        throw InputError
        (
            name_ + ": keys not used (unknown, or not read with these "
            "settings; the keys are documented in fdSettings.H): " + unused
        );
    }
}

} // End namespace fd
} // End namespace emp

// ************************************************************************* //
