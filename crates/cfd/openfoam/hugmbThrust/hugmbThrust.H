/*---------------------------------------------------------------------------*\
    hugmb: a propeller's thrust on the hull, for OpenFOAM v1912's
    sixDoFRigidBodyMotion (GPL-3.0-or-later, as OpenFOAM, against whose
    interfaces it is written).

Class
    Foam::sixDoFRigidBodyMotionRestraints::hugmbThrust

Description
    A force along a body-fixed direction through a body-fixed point (the
    shaft line): the thrust of a propeller, which turns with the hull (the
    stock restraints act in the global frame or along the velocity). Its
    magnitude holds the surge speed u (the velocity of the centre of mass
    along the direction) at the set speed:

        T = max(0, thrust + gain*(speed - u))

    thrust (N) is the drag of straight running at the set speed, gain
    (N s/m) the speed controller's proportional gain (0: a constant
    thrust).

    restraints
    {
        propeller
        {
            sixDoFRigidBodyMotionRestraint hugmbThrust;
            direction   (1 0 0);    // body axes
            position    (-0.8 0 -0.5); // on the shaft line, at t = 0
            thrust      289;        // N
            speed       0.5;        // m/s
            gain        1156;       // N s/m
        }
    }
\*---------------------------------------------------------------------------*/

#ifndef hugmbThrust_H
#define hugmbThrust_H

#include "sixDoFRigidBodyMotionRestraint.H"
#include "point.H"

namespace Foam
{
namespace sixDoFRigidBodyMotionRestraints
{

class hugmbThrust
:
    public sixDoFRigidBodyMotionRestraint
{
    //- Unit thrust direction, body axes
    vector direction_;

    //- A point of the thrust's line where it was at the start
    point position_;

    //- Thrust at the set speed, N
    scalar thrust_;

    //- Set surge speed, m/s
    scalar speed_;

    //- Proportional gain on the surge speed error, N s/m
    scalar gain_;

public:

    TypeName("hugmbThrust");

    hugmbThrust(const word& name, const dictionary& dict);

    virtual autoPtr<sixDoFRigidBodyMotionRestraint> clone() const
    {
        return autoPtr<sixDoFRigidBodyMotionRestraint>(new hugmbThrust(*this));
    }

    virtual ~hugmbThrust() = default;

    //- The thrust's point (on its line, moving with the body), force and
    //  moment, global frame
    virtual void restrain
    (
        const sixDoFRigidBodyMotion& motion,
        vector& restraintPosition,
        vector& restraintForce,
        vector& restraintMoment
    ) const;

    virtual bool read(const dictionary& dict);

    virtual void write(Ostream& os) const;
};

} // End namespace sixDoFRigidBodyMotionRestraints
} // End namespace Foam

#endif
