#include "caseGuards.H"

#include "IFstream.H"
#include "OSspecific.H"
#include "Pstream.H"
#include "sigFpe.H"
#include "entryChecks.H"

#include <cmath>

namespace Foam
{
namespace caseGuards
{

namespace
{

void checkControlDict(const argList& args)
{
    const fileName path = args.globalPath()/"system"/"controlDict";
    if (!isFile(path))
    {
        return;         // createTime names it
    }
    // (untrapped: a bad number reaches the checks as inf or nan)
    sigFpe::ignore untrapped;
    IFstream is(path);
    const dictionary dict(is);
    positiveScalar(dict, "deltaT");
    if (dict.found("writeInterval"))
    {
        positiveScalar(dict, "writeInterval");
    }
    for (const word key : {"startTime", "endTime"})
    {
        if (dict.found(key))
        {
            finiteScalar(dict, key);
        }
    }
}


void checkProcessorMeshes(const argList& args)
{
    List<bool> present(Pstream::nProcs(), false);
    present[Pstream::myProcNo()] =
        isDir(args.path()/"constant"/"polyMesh");
    Pstream::gatherList(present);
    Pstream::scatterList(present);
    string missing;
    forAll(present, proc)
    {
        if (!present[proc])
        {
            missing += " processor" + Foam::name(proc) + "/constant/polyMesh";
        }
    }
    if (!missing.empty())
    {
        FatalErrorInFunction
            << "a parallel run on " << Pstream::nProcs() << " processors"
            << " needs each processor's mesh; missing in "
            << args.globalPath() << ":" << missing.c_str()
            << " (decomposePar makes them)" << exit(FatalError);
    }
}


// Time names of the folders under dir left by an interrupted write.
wordList interruptedTimes(const fileName& dir)
{
    wordList times;
    for (const fileName& name : readDir(dir, fileName::DIRECTORY))
    {
        scalar value;
        const fileName time = dir/name;
        if (readScalar(name, value) && isFile(time/"demState.writing")
         && !isFile(time/"demState"))
        {
            times.append(name);
        }
    }
    return times;
}


void removeInterruptedWrites(const argList& args)
{
    wordList times = interruptedTimes(args.path());
    if (Pstream::parRun())
    {
        // The union over the processors: all continue from the same time.
        List<wordList> all(Pstream::nProcs());
        all[Pstream::myProcNo()] = times;
        Pstream::gatherList(all);
        Pstream::scatterList(all);
        times.clear();
        for (const wordList& procTimes : all)
        {
            for (const word& t : procTimes)
            {
                if (!times.found(t))
                {
                    times.append(t);
                }
            }
        }
    }
    for (const word& t : times)
    {
        Info<< "Removing time " << t << " of " << args.globalPath()
            << ": a write interrupted there left demState.writing without"
            << " demState; the run continues from the last complete time"
            << nl << endl;
        rmDir(args.path()/t);
    }
}

} // namespace


void beforeTime(const argList& args)
{
    checkControlDict(args);
    if (Pstream::parRun())
    {
        checkProcessorMeshes(args);
    }
    removeInterruptedWrites(args);
}

} // End namespace caseGuards
} // End namespace Foam
