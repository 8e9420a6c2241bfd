a<<<b<<<c>>>d>>>(e<<<f>>>(g));
static_cast<int>(x) < y >> 2;
x = a<b>>c;
