// The coupled strategy's vectors (a step's unknowns x, its history y) as
// named blocks: each block a run of `count` items of `width` values, packed
// one after the other in the order a formulation adds them.  A formulation
// declares its layout once (its CoupledLayout) and every pack, unpack,
// residual and scaling asks a block for its offsets; no offset is computed
// by hand.
#pragma once

namespace unifsi {

struct Block {
    int offset = 0, count = 0, width = 1;
    int at(int item) const { return offset + width * item; }  // the first value of an item
    int size() const { return count * width; }
    int end() const { return offset + size(); }
};

// Blocks one after the other; a block of no items takes no room.
class BlockPacking {
public:
    Block add(int count, int width) {
        const Block b{next_, count, width};
        next_ += count * width;
        return b;
    }
    int size() const { return next_; }

private:
    int next_ = 0;
};

}  // namespace unifsi
