#include "entryChecks.H"

#include <algorithm>
#include <cmath>
#include <vector>

namespace Foam
{

scalar finiteScalar(const dictionary& dict, const word& key)
{
    const scalar value = dict.get<scalar>(key);
    if (!std::isfinite(value))
    {
        FatalIOErrorInFunction(dict)
            << "entry '" << key << "' = " << value
            << " is not a finite number" << exit(FatalIOError);
    }
    return value;
}


scalar scalarInRange
(
    const dictionary& dict,
    const word& key,
    scalar low,
    scalar high,
    const char* range,
    bool lowOpen,
    bool highOpen
)
{
    const scalar value = finiteScalar(dict, key);
    const bool aboveLow = lowOpen ? value > low : value >= low;
    const bool belowHigh = highOpen ? value < high : value <= high;
    if (!(aboveLow && belowHigh))
    {
        FatalIOErrorInFunction(dict)
            << "entry '" << key << "' = " << value << " is outside "
            << range << exit(FatalIOError);
    }
    return value;
}


scalar positiveScalar(const dictionary& dict, const word& key)
{
    const scalar value = finiteScalar(dict, key);
    if (!(value > 0))
    {
        FatalIOErrorInFunction(dict)
            << "entry '" << key << "' = " << value << " must be > 0"
            << exit(FatalIOError);
    }
    return value;
}


vector finiteVector(const dictionary& dict, const word& key)
{
    const vector v = dict.get<vector>(key);
    if (!(std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z())))
    {
        FatalIOErrorInFunction(dict)
            << "entry '" << key << "' = " << v
            << " has a component that is not a finite number"
            << exit(FatalIOError);
    }
    return v;
}


vector unitDirection(const dictionary& dict, const word& key)
{
    const vector v = finiteVector(dict, key);
    const scalar length = mag(v);
    if (!(length > VSMALL))
    {
        FatalIOErrorInFunction(dict)
            << "entry '" << key << "' = " << v
            << " is a direction and must not be zero" << exit(FatalIOError);
    }
    return v/length;
}


label editDistance(const std::string& a, const std::string& b)
{
    std::vector<label> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
    {
        row[j] = label(j);
    }
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        label diagonal = row[0];
        row[0] = label(i);
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const label above = row[j];
            row[j] = std::min
            ({
                row[j] + 1, row[j - 1] + 1,
                diagonal + label(a[i - 1] != b[j - 1])
            });
            diagonal = above;
        }
    }
    return row[b.size()];
}


void checkKeywords
(
    const dictionary& dict,
    std::initializer_list<const char*> known,
    bool variablesAllowed
)
{
    for (const entry& e : dict)
    {
        const word& key = e.keyword();
        if (key == "FoamFile")
        {
            continue;
        }
        label nearestDistance = labelMax;
        const char* nearest = nullptr;
        bool isKnown = false;
        for (const char* name : known)
        {
            if (key == name)
            {
                isKnown = true;
                break;
            }
            const label distance = editDistance(key, name);
            if (distance < nearestDistance)
            {
                nearestDistance = distance;
                nearest = name;
            }
        }
        if (isKnown || (variablesAllowed && nearestDistance > 2))
        {
            continue;
        }
        OSstream& os = FatalIOError
        (
            "checkKeywords", __FILE__, __LINE__, dict.name(),
            e.startLineNumber(), e.endLineNumber()
        );
        os  << "unknown entry '" << key << "' in " << dict.dictName();
        if (nearest && nearestDistance <= 3)
        {
            os  << " (did you mean '" << nearest << "'?)";
        }
        os  << "; the entries known here are:";
        for (const char* name : known)
        {
            os  << ' ' << name;
        }
        FatalIOError.exit();
    }
}

} // End namespace Foam
