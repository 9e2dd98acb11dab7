/*---------------------------------------------------------------------------*\
Class
    mps::particleGenerator

Description
    Lays particles on a square lattice of spacing l0 from system/particleDict
    (the blockMesh of this code). Lattice points sit at
    origin + (i + 1/2, j + 1/2) l0, so a wall surface on a lattice line has
    its first particle row l0/2 inside the wall and the first fluid row l0/2
    in the fluid.

    Fluid regions are boxes, polygons or circles. A lattice point is fluid
    when its centre is inside, so each column holds a whole number of rows: a
    surface between two rows comes out a step of l0 high or low. With
    `surface: volume` the region's top row is laid by volume instead: along
    x, the part of a row each column's surface holds above its top particle
    is carried to the next column (error diffusion), and a column gains or
    loses its top particle when the carried volume passes half a particle.
    The water over any few columns is then the region's to within half a
    particle, so a curved surface keeps its shape (a cosine of 1.5 l0 keeps
    its amplitude, which the rows cut by a fifth), at the price of a step of
    l0 between some columns where the surface lies between rows.

    Walls are solids: boxes,
    polygons, circles, or polylines traced along the wetted surface with the solid on one side.
    A lattice point inside a solid at depth d below its surface is a wall
    particle when d < wallLayers l0, a dummy particle when
    d < (wallLayers + dummyLayers) l0, and dropped deeper down. Defaults:
    wallLayers = floor(max(gradient, laplacian radius)/l0), so that every
    neighbour a fluid particle's pressure terms reach carries a pressure, and
    dummyLayers = floor(number-density radius / l0), so that the deepest wall
    particles still see a full number density (radii from system/mpsSchemes).

    Usage (system/particleDict)
        particleSpacing: 0.0073       # l0 [m]
        origin: [0, 0]                # lattice origin [m], default (0 0)
        wallLayers: 3                 # optional
        dummyLayers: 2                # optional
        domain: {min: [-0.1, -0.1], max: [0.7, 0.8]}  # optional; particles must stay inside
        fluid:
          - {name: waterColumn, type: box, min: [0, 0], max: [0.146, 0.292]}
          - {name: pond, type: polygon, points: [[0, 0], [1, 0], [1, 0.2]]}
          - {name: wave, type: polygon, surface: volume,   # optional: lattice (default) | volume
             points: [[0, 0], [1.2, 0], [1.2, 0.22], [0.6, 0.18], [0, 0.22]]}
          - {name: drop, type: circle, centre: [0.5, 0.5], radius: 0.05}
        walls:
          - {name: tank, type: polyline, solid: right,
             points: [[0, 0.4], [0, 0], [0.584, 0], [0.584, 0.4]]}
          - {name: block, type: box, min: [0.3, 0], max: [0.35, 0.05]}
\*---------------------------------------------------------------------------*/
#pragma once

#include "core/particles.H"
#include "io/particleFile.H"

#include <filesystem>

namespace mps
{

class dictionary;

class particleGenerator
{
public:
    //- Read system/particleDict (and the radii of system/mpsSchemes, if present)
    explicit particleGenerator(const std::filesystem::path& caseDir);

    //- Generate the particles and the file information
    particles generate(particleFileInfo& info) const;

    int wallLayers() const { return wallLayers_; }
    int dummyLayers() const { return dummyLayers_; }

private:
    struct region
    {
        std::string name;
        std::string type;
        vector min = vector::Zero(), max = vector::Zero();
        std::vector<vector> points;
        //- For circles
        vector centre = vector::Zero();
        scalar radius = 0.0;
        //- Initial velocity of a fluid region [m/s]
        vector velocity = vector::Zero();
        //- For polylines: +1 when the solid is on the left of the walking direction, -1 on the right
        int solidSide = 0;
        //- For fluid: the top particle of each column laid by volume (surface: volume)
        bool surfaceByVolume = false;
    };

    static region readRegion(const dictionary& d, bool wall);
    //- About how many particles the regions make at spacing l0 (an upper estimate: fluid areas and
    //  the wall solids to the depth of their layers)
    double estimatedParticles() const;
    //- A spacing that would make more particles than the machine can hold is an input error
    void checkMemory(const dictionary& dict) const;
    //- Is x inside a fluid region
    static bool inside(const region& r, const vector& x);
    //- Depth of x below the surface of a solid, or a negative value if not in it
    static scalar depth(const region& r, const vector& x);
    //- Lay the top of a surface-by-volume region's columns so that their water follows its surface
    void laySurfaceByVolume(std::vector<std::pair<vector, int>>& fluid, int regionIndex) const;

    scalar l0_ = 0.0;
    vector origin_ = vector::Zero();
    int wallLayers_ = 0;
    int dummyLayers_ = 0;
    bool hasDomain_ = false;
    vector domainMin_ = vector::Zero(), domainMax_ = vector::Zero();
    std::vector<region> fluid_;
    std::vector<region> walls_;
};

} // namespace mps
