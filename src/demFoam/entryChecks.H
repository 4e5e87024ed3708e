/*---------------------------------------------------------------------------*\
  burdenFoam: entryChecks

Description
    Readers of dictionary entries that refuse what cannot be right, with a
    FatalIOError naming the file, the entry, the allowed range and the cause:
    a number that is not finite (1e400, #eval{ sqrt(-1.0) }: read with the
    floating-point trap off, so that it arrives as inf or nan and is named
    here rather than ending in a stack trace), out of its range, or a vector
    that is not finite or is zero where a direction is meant.

    checkKeywords refuses an entry a dictionary does not know, with the
    nearest known name ("did you mean"): a typo'd keyword would otherwise be
    ignored and its default used without a word. At the top level of
    demProperties other entries are the user's $variables, so only a name
    within two edits of a known one is refused there.

\*---------------------------------------------------------------------------*/

#ifndef entryChecks_H
#define entryChecks_H

#include "dictionary.H"
#include "vector.H"
#include "Enum.H"

#include <initializer_list>
#include <string>

namespace Foam
{

//- A finite scalar entry.
scalar finiteScalar(const dictionary& dict, const word& key);

//- A finite scalar entry in [low, high]; an end is open (excluded) when
//  its flag says so. range names the interval for the message.
scalar scalarInRange
(
    const dictionary& dict,
    const word& key,
    scalar low,
    scalar high,
    const char* range,
    bool lowOpen = false,
    bool highOpen = false
);

//- A finite scalar entry > 0.
scalar positiveScalar(const dictionary& dict, const word& key);

//- A vector entry with finite components.
vector finiteVector(const dictionary& dict, const word& key);

//- A finite non-zero vector entry (a direction), normalised.
vector unitDirection(const dictionary& dict, const word& key);

//- Refuses an entry of dict not among known (sub-dictionaries included),
//  naming the nearest known one. variablesAllowed: only names within two
//  edits of a known one are refused (the others are $variables).
void checkKeywords
(
    const dictionary& dict,
    std::initializer_list<const char*> known,
    bool variablesAllowed = false
);

//- The value of an enumeration named by entry key of dict (deflt when
//  the entry is absent), or a stop naming the entry and the allowed names.
template<class EnumType>
EnumType selectedEnum
(
    const Enum<EnumType>& names,
    const word& key,
    const dictionary& dict,
    EnumType deflt
)
{
    if (!dict.found(key))
    {
        return deflt;
    }
    const word name(dict.get<word>(key));
    if (!names.found(name))
    {
        FatalIOErrorInFunction(dict)
            << "entry '" << key << "' = " << name << " is not one of "
            << names.names() << exit(FatalIOError);
    }
    return names[name];
}

//- Edit (Levenshtein) distance of two names.
label editDistance(const std::string& a, const std::string& b);

} // End namespace Foam

#endif
