# The live viewer (wisp view): its own library, linked into the wisp program only.
