#include "collisionPairs.H"
#include <algorithm>
#include <cmath>

namespace
{
    inline bool overlap
    (
        const Foam::point& xi,
        const Foam::point& xj,
        const Foam::scalar di,
        const Foam::scalar dj
    )
    {
        const Foam::scalar reach = 0.5*(di + dj);
        return Foam::magSqr(xi - xj) < reach*reach;
    }

    //- Most bins per axis: three axes' indices fit in 63 bits
    constexpr std::uint64_t maxBins = (std::uint64_t(1) << 20) - 3;

    //- Below this many particles std::sort beats the radix sort
    constexpr std::size_t radixFrom = 2048;
}


void Foam::collisionPairs::sortKeys(const std::uint64_t maxKey) const
{
    const std::size_t n = keys_.size();

    if (n < radixFrom)
    {
        std::vector<std::pair<std::uint64_t, label>> kv(n);
        for (std::size_t k = 0; k < n; ++k)
        {
            kv[k] = {keys_[k], order_[k]};
        }
        std::sort(kv.begin(), kv.end());
        for (std::size_t k = 0; k < n; ++k)
        {
            keys_[k] = kv[k].first;
            order_[k] = kv[k].second;
        }
        return;
    }

    // LSD radix sort, as many passes as maxKey needs; digits of about
    // log2(n) bits keep the counting arrays no larger than the data, and
    // at most 11 bits keep the 2^bits places a pass writes to in the cache
    int bits = 8;
    while (bits < 11 && (std::size_t(1) << (bits + 1)) <= n)
    {
        ++bits;
    }
    const std::uint64_t mask = (std::uint64_t(1) << bits) - 1;
    keysTmp_.resize(n);
    orderTmp_.resize(n);
    counts_.resize(mask + 2);

    for (int shift = 0; shift < 64 && (maxKey >> shift); shift += bits)
    {
        std::fill(counts_.begin(), counts_.end(), 0);
        for (std::size_t k = 0; k < n; ++k)
        {
            ++counts_[((keys_[k] >> shift) & mask) + 1];
        }
        for (std::size_t b = 1; b < counts_.size(); ++b)
        {
            counts_[b] += counts_[b - 1];
        }
        for (std::size_t k = 0; k < n; ++k)
        {
            const label to = counts_[(keys_[k] >> shift) & mask]++;
            keysTmp_[to] = keys_[k];
            orderTmp_[to] = order_[k];
        }
        keys_.swap(keysTmp_);
        order_.swap(orderTmp_);
    }
}


void Foam::collisionPairs::overlapping
(
    const UList<point>& x,
    const scalarUList& d,
    const bool bruteForce,
    DynamicList<labelPair>& pairs
) const
{
    pairs.clear();
    const label n = x.size();
    if (n < 2)
    {
        return;
    }

    if (bruteForce)
    {
        for (label i = 0; i < n; ++i)
        {
            for (label j = i + 1; j < n; ++j)
            {
                if (overlap(x[i], x[j], d[i], d[j]))
                {
                    pairs.append(labelPair(i, j));
                }
            }
        }
        return;
    }

    // Grid: bins at least the largest diameter wide (an overlapping pair is
    // closer than that), a layer of empty bins around the particles
    scalar dMax = 0;
    point lo = x[0];
    point hi = x[0];
    for (label i = 0; i < n; ++i)
    {
        dMax = max(dMax, d[i]);
        lo = min(lo, x[i]);
        hi = max(hi, x[i]);
    }
    if (!(dMax > 0))
    {
        return;
    }

    std::uint64_t nBins[3];
    scalar inv[3];
    for (direction a = 0; a < 3; ++a)
    {
        const scalar extent = hi[a] - lo[a];
        const scalar bin = max(dMax*(1 + 1e-9), extent/scalar(maxBins));
        inv[a] = 1/bin;
        nBins[a] =
            std::min<std::uint64_t>
            (
                maxBins, std::uint64_t(std::floor(extent*inv[a])) + 1
            );
    }
    const std::uint64_t nx = nBins[0] + 2;
    const std::uint64_t nxy = nx*(nBins[1] + 2);

    keys_.resize(n);
    order_.resize(n);
    std::uint64_t maxKey = 0;
    for (label i = 0; i < n; ++i)
    {
        std::uint64_t ijk[3];
        for (direction a = 0; a < 3; ++a)
        {
            // x >= lo: truncation is the floor
            const std::int64_t s = std::int64_t((x[i][a] - lo[a])*inv[a]);
            ijk[a] = 1 + std::min<std::uint64_t>
            (
                nBins[a] - 1, s > 0 ? std::uint64_t(s) : 0
            );
        }
        keys_[i] = ijk[0] + nx*ijk[1] + nxy*ijk[2];
        order_[i] = i;
        maxKey = std::max(maxKey, keys_[i]);
    }
    sortKeys(maxKey);

    // A sentinel beyond every key ends the scans below
    keys_.push_back(~std::uint64_t(0));
    order_.push_back(-1);

    xSorted_.resize(n);
    dSorted_.resize(n);
    for (label k = 0; k < n; ++k)
    {
        xSorted_[k] = x[order_[k]];
        dSorted_[k] = d[order_[k]];
    }

    // Places k, l in key order
    auto test = [&](const std::size_t k, const std::size_t l)
    {
        if (overlap(xSorted_[k], xSorted_[l], dSorted_[k], dSorted_[l]))
        {
            const label i = order_[k];
            const label j = order_[l];
            pairs.append(labelPair(min(i, j), max(i, j)));
        }
    };

    // The forward half of the neighbourhood: this row (this bin after the
    // particle, and the next bin), and three bins in each of the rows
    // (y+1, z), (y-1, z+1), (y, z+1), (y+1, z+1)
    const std::uint64_t rows[4] = {nx, nxy - nx, nxy, nxy + nx};
    std::size_t cursor[4] = {0, 0, 0, 0};
    const std::size_t m = keys_.size() - 1;
    const std::uint64_t* keys = keys_.data();

    // Sparse rows (fewer particles than rows of bins): two scans per
    // particle over key ranges holding those bins -- the rest of this row
    // and the next one up to x+1, and the rows y-1 .. y+1 of the layer
    // z+1 -- test the few extra particles in them instead of finding the
    // bins exactly.  The same pairs either way.
    const bool sparse = std::uint64_t(m) < nBins[1]*nBins[2];
    if (sparse)
    {
        std::size_t c = 0;
        for (std::size_t k = 0; k < m; ++k)
        {
            const std::uint64_t key = keys[k];
            for (std::size_t l = k + 1; keys[l] <= key + nx + 1; ++l)
            {
                test(k, l);
            }
            const std::uint64_t first = key + nxy - nx - 1;
            const std::uint64_t last = key + nxy + nx + 1;
            while (keys[c] < first)
            {
                ++c;
            }
            for (std::size_t l = c; keys[l] <= last; ++l)
            {
                test(k, l);
            }
        }
        Foam::sort(pairs);
        return;
    }

    for (std::size_t k = 0; k < m; ++k)
    {
        const std::uint64_t key = keys[k];

        for (std::size_t l = k + 1; keys[l] <= key + 1; ++l)
        {
            test(k, l);
        }

        for (int r = 0; r < 4; ++r)
        {
            const std::uint64_t first = key + rows[r] - 1;
            const std::uint64_t last = key + rows[r] + 1;
            std::size_t& c = cursor[r];
            while (keys[c] < first)
            {
                ++c;
            }
            for (std::size_t l = c; keys[l] <= last; ++l)
            {
                test(k, l);
            }
        }
    }

    Foam::sort(pairs);
}
