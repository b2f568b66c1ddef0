/*---------------------------------------------------------------------------*\
    hugmb: a propeller's thrust on the hull (see hugmbThrust.H).
\*---------------------------------------------------------------------------*/

#include "hugmbThrust.H"
#include "addToRunTimeSelectionTable.H"
#include "sixDoFRigidBodyMotion.H"

namespace Foam
{
namespace sixDoFRigidBodyMotionRestraints
{
    defineTypeNameAndDebug(hugmbThrust, 0);

    addToRunTimeSelectionTable
    (
        sixDoFRigidBodyMotionRestraint,
        hugmbThrust,
        dictionary
    );
}
}

Foam::sixDoFRigidBodyMotionRestraints::hugmbThrust::hugmbThrust
(
    const word& name,
    const dictionary& dict
)
:
    sixDoFRigidBodyMotionRestraint(name, dict),
    direction_(1, 0, 0),
    position_(Zero),
    thrust_(0),
    speed_(0),
    gain_(0)
{
    read(dict);
}

void Foam::sixDoFRigidBodyMotionRestraints::hugmbThrust::restrain
(
    const sixDoFRigidBodyMotion& motion,
    vector& restraintPosition,
    vector& restraintForce,
    vector& restraintMoment
) const
{
    // The shaft line in the global frame: it turns and moves with the hull.
    const vector axis = motion.orientation() & direction_;
    const scalar u = motion.velocity(motion.centreOfMass()) & axis;
    const scalar t = max(scalar(0), thrust_ + gain_*(speed_ - u));

    restraintPosition = motion.transform(position_);
    restraintForce = t*axis;
    restraintMoment = Zero;

    if (motion.report())
    {
        Info<< " surge speed " << u << " thrust " << t << endl;
    }
}

bool Foam::sixDoFRigidBodyMotionRestraints::hugmbThrust::read
(
    const dictionary& dict
)
{
    sixDoFRigidBodyMotionRestraint::read(dict);

    sDoFRBMRCoeffs_.readEntry("direction", direction_);
    const scalar n = mag(direction_);
    if (n < VSMALL)
    {
        FatalErrorInFunction
            << "direction has zero length" << abort(FatalError);
    }
    direction_ /= n;
    sDoFRBMRCoeffs_.readEntry("position", position_);
    sDoFRBMRCoeffs_.readEntry("thrust", thrust_);
    sDoFRBMRCoeffs_.readEntry("speed", speed_);
    sDoFRBMRCoeffs_.readEntry("gain", gain_);
    if (thrust_ < 0 || speed_ < 0 || gain_ < 0)
    {
        FatalErrorInFunction
            << "thrust, speed and gain must not be negative" << abort(FatalError);
    }

    return true;
}

void Foam::sixDoFRigidBodyMotionRestraints::hugmbThrust::write
(
    Ostream& os
) const
{
    os.writeEntry("direction", direction_);
    os.writeEntry("position", position_);
    os.writeEntry("thrust", thrust_);
    os.writeEntry("speed", speed_);
    os.writeEntry("gain", gain_);
}
