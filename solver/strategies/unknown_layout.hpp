// The coupled strategy's vectors (a step's unknowns x, its history y) as
// named blocks: each block a run of `count` items of Width values (a scalar
// per item, or a vector's two components), packed one after the other in the
// order a formulation adds them.  A formulation declares its layout once (its
// CoupledLayout) and every pack, unpack, residual and scaling asks a block
// for its offsets; no offset is computed by hand.  The width is part of the
// type, so that an item's offset costs what a hand-written 2 i did.
#pragma once

namespace unifsi {

template <int Width>
struct Block {
    static constexpr int width = Width;
    int offset = 0, count = 0;
    int at(int item) const { return offset + Width * item; }  // the first value of an item
    int size() const { return count * Width; }
    int end() const { return offset + size(); }
};
using ScalarBlock = Block<1>;
using VectorBlock = Block<2>;

// Blocks one after the other; a block of no items takes no room.
class BlockPacking {
public:
    template <int Width>
    Block<Width> add(int count) {
        const Block<Width> b{next_, count};
        next_ += count * Width;
        return b;
    }
    int size() const { return next_; }

private:
    int next_ = 0;
};

}  // namespace unifsi
