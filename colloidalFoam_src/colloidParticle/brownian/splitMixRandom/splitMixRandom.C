#include "splitMixRandom.H"

#include <cmath>

constexpr Foam::scalar Foam::splitMixRandom::ulp53;

namespace
{
    //- The ziggurat of 256 layers of equal area V under exp(-x^2/2), the
    //  base layer's tail beyond R included (Marsaglia & Tsang 2000)
    struct ziggurat
    {
        static constexpr int layers = 256;
        static constexpr double R = 3.6541528853610088;
        static constexpr double V = 0.00492867323399;

        //- Layer i spans |x| < x[i], at heights f(x[i]) .. f(x[i+1]);
        //  x[0] = V/f(R), the width of a rectangle of the base layer's area
        double x[layers + 1];

        //- x[i+1]/x[i]: below it a layer's abscissa is under the curve
        double inside[layers];

        ziggurat()
        {
            double f = std::exp(-0.5*R*R);
            x[0] = V/f;
            x[1] = R;
            for (int i = 2; i < layers; ++i)
            {
                x[i] = std::sqrt(-2*std::log(V/x[i - 1] + f));
                f = std::exp(-0.5*x[i]*x[i]);
            }
            x[layers] = 0;
            for (int i = 0; i < layers; ++i)
            {
                inside[i] = x[i + 1]/x[i];
            }
        }
    };

    const ziggurat& table()
    {
        static const ziggurat t;
        return t;
    }
}


Foam::scalar Foam::splitMixRandom::GaussNormal()
{
    const ziggurat& z = table();
    for (;;)
    {
        const std::uint64_t b = bits();
        const double u = 2*(double(b >> 11)*ulp53) - 1;
        const int i = int(b & 0xFF);
        if (std::fabs(u) < z.inside[i])
        {
            return u*z.x[i];
        }
        if (i == 0)
        {
            // The tail |x| > R (Marsaglia 1964)
            double t, y;
            do
            {
                t = -std::log(1 - sample01())/ziggurat::R;
                y = -std::log(1 - sample01());
            } while (2*y < t*t);
            return u < 0 ? -(ziggurat::R + t) : ziggurat::R + t;
        }
        // The wedge between the layer's rectangle and the curve
        const double xi = u*z.x[i];
        const double f0 = std::exp(-0.5*(z.x[i]*z.x[i] - xi*xi));
        const double f1 = std::exp(-0.5*(z.x[i + 1]*z.x[i + 1] - xi*xi));
        if (f1 + sample01()*(f0 - f1) < 1)
        {
            return xi;
        }
    }
}
