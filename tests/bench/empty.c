/* empty.c - a program that does nothing, linked with splane's shared libraries (make
 * bench): the start-up every splane process pays before its own work, the baseline of
 * the numeric job's ratio in bench.sh. */
int main(void)
{
    return 0;
}
