// expect error: 4:5 cannot assign to read-only global 'P'
surface err_read_only()
{
    P = 0;
}
